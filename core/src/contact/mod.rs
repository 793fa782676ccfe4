//! Wheel–rail contact laws, each a pure function of its inputs.
//!
//! The pipeline for one contact, in the order the simulation calls it:
//!
//! 1. [`table`]: the contact geometry at the wheel's lateral shift (rolling radius, contact
//!    angle, transverse radii), built by the host from profiles into fixed arrays;
//! 2. [`hertz`]: the contact ellipse and the normal force from the penetration;
//! 3. [`kalker`]: the linear creep coefficients and the linear creep forces;
//! 4. [`saturation`]: Johnson–Vermeulen (Shen–Hedrick–Elkins) saturation to μN;
//! 5. [`stick_slip`]: the per-contact stick–slip state machine, or the smooth
//!    falling-friction law;
//! 6. [`equivalent`]: for a wheel with tread and flange points, whether each point meets
//!    friction on its own or the wheel does as one equivalent contact.

pub mod elliptic;
pub mod equivalent;
pub mod hertz;
pub mod kalker;
mod kalker_table;
pub mod node_laws;
pub mod output;
pub mod saturation;
pub mod stick_slip;
pub mod table;
#[cfg(feature = "serde")]
mod table_serde;
pub mod wheel;
