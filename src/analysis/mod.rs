//! The chapter's frequency-domain method (sections 26.3-26.6) for every FMU we ship, from the
//! same model code as the FMUs: natural frequencies, damping ratios and mode shapes, frequency
//! responses of every output to each road input (with the wheelbase delay of Eq. 26.95), response
//! PSDs on an ISO 8608 road at speed V (Eq. 26.5), r.m.s. values (Eqs. 26.6, 26.32, 26.33), and
//! the sweeps of Figs. 26.16 and 26.17; the ISO 2631-1 weighted a_w of each weighted output and
//! the left/right coherence of the two tracks (`iso`); and the first-harmonic solution of the
//! nonlinear quarter car of section 26.7.1 (`describing_function`). `ride-comfort analyze`
//! (src/bin/ride-comfort.rs) is the command line; `report` gathers one analysis for the table
//! and the JSON, `plot` draws it.

pub mod describing_function;
pub mod iso;
pub mod model;
pub mod modes;
pub mod params;
pub mod plot;

pub mod report;
pub mod response;
pub mod spectral;
pub mod sweep;

pub use model::{model_ids, Model, RoadInputs};
pub use params::Setting;
pub use response::{harmonic, AxleDelay, Complex, Harmonic};
pub use spectral::{response_psd, rms, Hooks, RmsValues, RoadCase, RELATIVE_TOLERANCE};
