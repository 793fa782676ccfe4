//! railslip benchmarks live in `benches/`; this library holds what several of them share:
//! the floating-point operation count of one step ([`flops`]), for the roofline the step
//! bench prints.

pub mod flops {
    //! Floating-point operations of one `Simulation::step()` on the paper model, counted by
    //! hand from the code (every `+ − × ÷ √` on an f64 counts one; a compare or a sign
    //! flip none; a `libm::sincos` counts [`SINCOS`]). The mode-dependent part is exact for
    //! the code as it is; the wagon and contact part, which does not depend on the modes,
    //! is an estimate (±30 %).

    /// Wheelsets, each reading and loading both rails at one point.
    const WHEELSETS: usize = 4;
    /// Rails.
    const RAILS: usize = 2;

    /// One `libm::sincos` of a small argument: the two kernel polynomials and the
    /// reduction, about 40 operations.
    pub const SINCOS: usize = 40;

    /// The wagon and contact side, independent of the modes (estimate): eight wheels of
    /// contact law at one point each (≈ 300 each with the table lookup, one `sincos`, and
    /// the friction update), the connection elements (≈ 2 500), the seven frames (≈ 900,
    /// seven `sincos`), body and gyroscopic loads (≈ 300) and the wagon's Newmark
    /// predictor, corrector and force sums on 78 DOF (≈ 1 100).
    pub const WAGON_AND_CONTACTS: usize = 8 * 300 + 2_500 + 900 + 300 + 1_100;

    /// Per mode, both rails: predictor (6 per value, 5 fields), support combinations (15),
    /// Newmark solve of two bending groups (27 each) and torsion (9), and the divergence
    /// guard's sum (1 per displacement, 5 fields).
    const TRACK_PER_MODE_PER_RAIL: usize = 5 * 6 + 15 + 2 * 27 + 9 + 5;

    /// Per mode and wheelset: the shapes' rotation recurrence (6), the point flexibility
    /// (1 + 2·2), each rail's seven series sums (7·2) and three load scatters (3·2).
    const CONTACT_PER_MODE_PER_WHEELSET: usize = 6 + 5 + RAILS * (7 * 2 + 3 * 2);

    /// The supports' ΦᵀΦ per rail for `modes` modes in `bays` bays (`track::aliasing`):
    /// three fields, each folding the aliased modes (1 each), scaling the bays − 1 patterns
    /// (1 each) and unfolding every mode that is not pinned-pinned (1 each).
    fn gram_per_rail(modes: usize, bays: usize) -> usize {
        let own = (bays - 1).min(modes);
        let nodes = modes / bays;
        let aliased = modes - own - nodes;
        3 * (aliased + own + (own + aliased))
    }

    /// Floating-point operations of one step at `modes` modes per field over `bays` bays.
    pub fn per_step(modes: usize, bays: usize) -> usize {
        let track = RAILS * (modes * TRACK_PER_MODE_PER_RAIL + gram_per_rail(modes, bays));
        let contacts = WHEELSETS * (modes * CONTACT_PER_MODE_PER_WHEELSET + SINCOS);
        track + contacts + WAGON_AND_CONTACTS
    }

    /// Of [`per_step`], the part that grows with the modes (exact).
    pub fn modal_per_step(modes: usize, bays: usize) -> usize {
        per_step(modes, bays) - WAGON_AND_CONTACTS
    }

    /// The peak this build can reach on one core of the measuring machine, flops per
    /// cycle: an AMD Zen 3 core (EPYC, family 25) issues two FP multiplies and two FP adds
    /// per cycle; the default x86_64 target has SSE2's two f64 lanes and no FMA (which
    /// railslip does not use, for bit-identical results across targets): 2·2 + 2·2 = 8.
    /// With AVX2 and FMA the hardware's own peak is 16.
    pub const PEAK_FLOPS_PER_CYCLE: usize = 8;
}
