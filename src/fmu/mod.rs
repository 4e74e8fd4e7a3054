//! The FMUs this crate builds: each is a [`crate::fmi2::Fmi2Model`]
//! here and a one-line `cdylib` crate under `fmu/<ModelIdentifier>/`.
//! [`registry`] lists them for the packager (`auv-formation fmu package`):
//! adding an FMU is one line there plus its crate directory.

pub mod common;
pub mod controller;
pub mod plant;
pub mod probe;
pub mod systems;

use crate::fmi2::{xml, Fmi2Model};

/// What the packager needs to know about one FMU.
#[derive(Debug, Clone, Copy)]
pub struct FmuEntry {
    /// `modelIdentifier`: the name of the `fmu/<id>/` crate, its library and the `.fmu`.
    pub model_identifier: &'static str,
    /// Writes `modelDescription.xml`.
    pub model_description: fn() -> Result<String, String>,
    /// Writes the Markdown variable reference.
    pub markdown: fn() -> Result<String, String>,
    /// The GUID.
    pub guid: fn() -> Result<String, String>,
}

impl FmuEntry {
    /// The entry of model `M`.
    pub fn of<M: Fmi2Model>() -> Self {
        FmuEntry {
            model_identifier: M::MODEL_IDENTIFIER,
            model_description: xml::model_description::<M>,
            markdown: xml::markdown::<M>,
            guid: xml::guid::<M>,
        }
    }
}

/// Every FMU of the project, in packaging order.
pub fn registry() -> Vec<FmuEntry> {
    vec![
        FmuEntry::of::<probe::Fmi2Probe>(),
        FmuEntry::of::<plant::AuvFormationPlant>(),
        FmuEntry::of::<controller::AuvFormationController>(),
    ]
}

/// The FMUs the project ships (`auv-formation fmu package` without
/// `--model`): every entry of [`registry`] but the test fixture of the FMI
/// layer, [`probe::Fmi2Probe`], which its tests build themselves.
pub fn deliverables() -> Vec<FmuEntry> {
    registry()
        .into_iter()
        .filter(|e| e.model_identifier != <probe::Fmi2Probe as Fmi2Model>::MODEL_IDENTIFIER)
        .collect()
}

/// The entry called `model_identifier`.
pub fn find(model_identifier: &str) -> Option<FmuEntry> {
    registry()
        .into_iter()
        .find(|e| e.model_identifier == model_identifier)
}
