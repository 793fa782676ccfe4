//! Everything a simulation is built from: plain `Copy` data in SI units, validated once by
//! [`Simulation::new`](super::Simulation::new).

use crate::ParamError;
use crate::ValidRange;
use crate::alignment::CurveParams;
use crate::contact::equivalent::SaturationRule;
use crate::contact::hertz::Elastic;
use crate::contact::stick_slip::FrictionLaw;
use crate::track::TrackParams;
use crate::wagon::WagonParams;

/// The production time step, s: 1e-4 (docs/models.md §6, "about 1e-4 s implicit"). The
/// stiffest explicitly treated element (the Hertz contact against the rail's modal mass)
/// then sits at h·ω ≈ 0.7 at twice the static wheel load (the check in `Simulation::new`
/// refuses 1.0 and above, i.e. h above about 1.4e-4 s for the paper wagon); the step-size test shows that
/// halving it changes the results that matter by less than the stated tolerances.
pub const DEFAULT_STEP_S: f64 = 1e-4;

/// Valid running speeds, m/s: [1e-5, 50]. Below 0.01 mm/s the creepages' 1/V leaves the
/// range where the stability check's derivatives mean anything; the check itself
/// (`stability.rs`) then sets the lowest speed a step holds, 5.7 m/s at the scenarios'
/// default 5e-5 s.
pub const SPEED_RANGE_MPS: ValidRange = ValidRange::closed(1e-5, 50.0);

/// Valid time steps, s: [1e-6, 5e-4]. Above 5e-4 the explicit contact terms lose
/// stability (h·ω → 2) for any realistic rail; below 1e-6 a run is pointlessly slow.
pub const STEP_RANGE_S: ValidRange = ValidRange::closed(1e-6, 5e-4);

/// The parameters of one simulation.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SimParams {
    /// The wagon. Default: [`WagonParams::loaded`].
    pub wagon: WagonParams,
    /// The track; it is stepped by [`Self::step_s`] and its window start is placed by
    /// `Simulation::new` around the wagon. Default AS 60 on 0.685 m.
    pub track: TrackParams,
    /// The alignment. Default: the paper's 240 m curve ([`CurveParams::paper_240m`]).
    pub curve: CurveParams,
    /// Wheel–rail friction law. Default: stick–slip with μs = 0.3, μk = 0.22 (the paper).
    pub friction: FrictionLaw,
    /// What a two-point wheel's friction limit applies to: each point, or the wheel as one
    /// equivalent contact. Default [`SaturationRule::Wheel`], the paper's look-up-table
    /// contact (`crate::contact::equivalent`).
    pub saturation: SaturationRule,
    /// Wheel and rail steel. Default E = 2.06e11 Pa, ν = 0.3.
    pub elastic: Elastic,
    /// Running speed, m/s. Default 50 km/h.
    pub speed_mps: f64,
    /// Time step h, s. Default [`DEFAULT_STEP_S`].
    pub step_s: f64,
    /// Station of the car body's centre at t = 0, m along the alignment. Default: the
    /// leading wheelset 5 m past the alignment's start.
    pub start_m: f64,
}

impl SimParams {
    /// The paper's case: 240 m curve, 65 mm cant, 50 km/h, μs 0.3, μk 0.22, loaded wagon.
    pub fn paper_240m() -> Self {
        let wagon = WagonParams::loaded();
        let g = &wagon.geometry;
        let lead_m = g.bogie_half_distance_m + g.half_wheelbase_m;
        Self {
            wagon,
            track: TrackParams::DEFAULT,
            curve: CurveParams::paper_240m(),
            friction: FrictionLaw::StickSlip {
                mu_static: 0.3,
                mu_kinetic: 0.22,
            },
            saturation: SaturationRule::Wheel,
            elastic: Elastic::STEEL,
            speed_mps: 50.0 / 3.6,
            step_s: DEFAULT_STEP_S,
            start_m: lead_m + 5.0,
        }
    }

    /// Checks every field that needs no other part of the model.
    ///
    /// # Errors
    ///
    /// The first [`ParamError`]: `sim.speed_mps`, `sim.step_s`, `sim.start_m`, or one of
    /// the wagon's, curve's, friction law's or steel's own checks.
    pub fn validate(&self) -> Result<(), ParamError> {
        ParamError::check("sim.speed_mps", self.speed_mps, SPEED_RANGE_MPS)?;
        ParamError::check("sim.step_s", self.step_s, STEP_RANGE_S)?;
        ParamError::check("sim.start_m", self.start_m, ValidRange::FINITE)?;
        self.wagon.validate()?;
        self.curve.validate()?;
        self.friction.validated()?;
        ParamError::positive("sim.elastic.young_pa", self.elastic.young_pa)?;
        ParamError::check(
            "sim.elastic.poisson",
            self.elastic.poisson,
            ValidRange::closed_open(0.0, 0.5),
        )?;
        Ok(())
    }
}

impl Default for SimParams {
    fn default() -> Self {
        Self::paper_240m()
    }
}
