//! The `[optimizer]` section of the scenario file: which algorithm the DMPC
//! runs and its parameters, with the paper's values as defaults (Section 4.1:
//! m = 50, A = 20, a = 0.2, b = 1, z_init = 140, z_fin = 70, γ = 0.4; FWA
//! a = 0.04, b = 1, z = 100; PSO w = 0.707, c1 = c2 = 2; improved GWO B = 0.8,
//! a = 2; 50 generations per control step).
//!
//! `population` maps per algorithm: it is the number of **fireworks** n for
//! `mlotfwa`, `fwa` and `lotfwa` (default 5; their per-generation spark budget is
//! `sparks`), and the number of **individuals** for `pso` and `gwo` (default 50).
//! Left out, each algorithm gets its own default.
//!
//! ```toml
//! [optimizer]
//! algorithm = "mlotfwa"
//! generations = 50
//! time_limit_ms = 20.0
//! ```
//!
//! ## References
//! * Li, Sun, Wu, Zhang (2024), J. Mar. Sci. Eng. 12, 1698 — Section 4.1 parameters.

use crate::optim::{
    Algorithm, Explosion, FwaParams, GwoParams, Limits, LotfwaParams, MlotfwaParams, PsoParams,
    Selection, Settings,
};
use serde::{Deserialize, Serialize};
use std::time::Duration;

/// The `[optimizer]` section (every field optional; defaults are the paper's).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OptimizerConfig {
    /// Which algorithm: `mlotfwa` (default), `fwa`, `lotfwa`, `pso`, `gwo`.
    pub algorithm: Algorithm,
    /// Fireworks n (fireworks family, default 5) or individuals (PSO/GWO,
    /// default 50); `None` = the algorithm's default.
    pub population: Option<usize>,
    /// Explosion sparks per generation m (fireworks family; 50).
    pub sparks: usize,
    /// Generations per solve (50 per control step in the DMPC).
    pub generations: usize,
    /// Optional evaluation budget per solve (in addition to `generations`).
    pub max_evaluations: Option<u64>,
    /// Optional wall-time limit per solve, milliseconds (checked once per generation).
    pub time_limit_ms: Option<f64>,
    /// MLoTFWA spark-count lower bound a (0.2).
    pub spark_min_fraction: f64,
    /// MLoTFWA spark-count upper bound b (1.0).
    pub spark_max_fraction: f64,
    /// Total explosion amplitude A, in box widths (20; MLoTFWA's Lévy steps
    /// carry the extra factor 0.01 of Eq. 23).
    pub amplitude: f64,
    /// MLoTFWA minimum amplitude at the start of a solve (1.0, units of A).
    pub min_amplitude_init: f64,
    /// MLoTFWA minimum amplitude at the end of a solve (1e-12, units of A;
    /// also the core amplitude's floor).
    pub min_amplitude_final: f64,
    /// MLoTFWA Gaussian sparks in the first generation z_init (140; a
    /// percentage of the explosion sparks, or a count, per `gaussian_as_percent`).
    pub gaussian_init: f64,
    /// MLoTFWA Gaussian sparks in the last generation z_fin (70; as z_init).
    pub gaussian_final: f64,
    /// MLoTFWA learning factor γ (0.4).
    pub learning_rate: f64,
    /// MLoTFWA: read z_init / z_fin as percentages of the generation's
    /// explosion sparks instead of counts (true).
    pub gaussian_as_percent: bool,
    /// MLoTFWA: largest amplitude of the other fireworks as a multiple of
    /// the core (best) firework's amplitude (`inf`: unbounded).
    pub amplitude_cap: f64,
    /// MLoTFWA: the share of the core firework's sparks that must beat it
    /// for its amplitude to grow (0.2, the 1/5 success rule).
    pub success_rate: f64,
    /// MLoTFWA: the core amplitude's factor after a success (1.2).
    pub core_amplification: f64,
    /// MLoTFWA: the core amplitude's factor otherwise (0.8).
    pub core_reduction: f64,
    /// MLoTFWA: add GFWA's guided spark to each firework's explosion (true).
    pub guided_sparks: bool,
    /// MLoTFWA explosion: `levy` (the paper's) or `uniform` (every
    /// coordinate in a uniform box; not the paper's).
    pub explosion: Explosion,
    /// MLoTFWA selection: `elitist` (the paper's) or `independent`
    /// (LoTFWA's, one lineage per firework; not the paper's).
    pub selection: Selection,
    /// MLoTFWA: the share of the budget spent first with the uniform
    /// explosion and independent selection (0.2; 0 is the paper's algorithm).
    pub exploration_phase: f64,
    /// FWA spark-count lower bound a (0.04).
    pub fwa_spark_min_fraction: f64,
    /// FWA spark-count upper bound b (1.0).
    pub fwa_spark_max_fraction: f64,
    /// FWA Gaussian sparks per generation z (100, a count).
    pub fwa_gaussian_sparks: usize,
    /// LoTFWA amplitude amplification after an improvement (1.2).
    pub lotfwa_amplification: f64,
    /// LoTFWA amplitude reduction otherwise (0.9).
    pub lotfwa_reduction: f64,
    /// LoTFWA fraction of sparks averaged for the guiding vector (0.2).
    pub lotfwa_guide_fraction: f64,
    /// PSO inertia weight w (0.707).
    pub pso_inertia: f64,
    /// PSO individual learning factor c1 (2.0).
    pub pso_cognitive: f64,
    /// PSO social learning factor c2 (2.0).
    pub pso_social: f64,
    /// PSO velocity limit per coordinate, in box widths (1.0).
    pub pso_max_velocity: f64,
    /// GWO convergence factor a at the start (2.0; falls linearly to 0).
    pub gwo_convergence: f64,
    /// GWO balance factor B (0.8): weight of the alpha wolf's pull.
    pub gwo_balance: f64,
}

impl Default for OptimizerConfig {
    fn default() -> Self {
        let m = MlotfwaParams::default();
        let f = FwaParams::default();
        let l = LotfwaParams::default();
        let p = PsoParams::default();
        let g = GwoParams::default();
        OptimizerConfig {
            algorithm: Algorithm::Mlotfwa,
            population: None,
            sparks: m.sparks,
            generations: 50,
            max_evaluations: None,
            time_limit_ms: None,
            spark_min_fraction: m.spark_min_fraction,
            spark_max_fraction: m.spark_max_fraction,
            amplitude: m.amplitude,
            min_amplitude_init: m.min_amplitude_init,
            min_amplitude_final: m.min_amplitude_final,
            gaussian_init: m.gaussian_init,
            gaussian_final: m.gaussian_final,
            learning_rate: m.learning_rate,
            gaussian_as_percent: m.gaussian_as_percent,
            amplitude_cap: m.amplitude_cap,
            success_rate: m.success_rate,
            core_amplification: m.core_amplification,
            core_reduction: m.core_reduction,
            guided_sparks: m.guided_sparks,
            explosion: m.explosion,
            selection: m.selection,
            exploration_phase: m.exploration_phase,
            fwa_spark_min_fraction: f.spark_min_fraction,
            fwa_spark_max_fraction: f.spark_max_fraction,
            fwa_gaussian_sparks: f.gaussian_sparks,
            lotfwa_amplification: l.amplification,
            lotfwa_reduction: l.reduction,
            lotfwa_guide_fraction: l.guide_fraction,
            pso_inertia: p.inertia,
            pso_cognitive: p.cognitive,
            pso_social: p.social,
            pso_max_velocity: p.max_velocity,
            gwo_convergence: g.convergence,
            gwo_balance: g.balance,
        }
    }
}

impl OptimizerConfig {
    /// Check every field (and the parameters of every algorithm).
    ///
    /// # Errors
    /// [`crate::Error::Config`] with the field path `optimizer.<field>`.
    pub fn validate(&self) -> crate::Result<()> {
        if self.generations == 0 {
            return Err(crate::Error::config(
                "optimizer.generations",
                "must be at least 1",
            ));
        }
        if self.max_evaluations == Some(0) {
            return Err(crate::Error::config(
                "optimizer.max_evaluations",
                "must be at least 1 when given",
            ));
        }
        if let Some(t) = self.time_limit_ms {
            if !(t > 0.0 && t.is_finite()) {
                return Err(crate::Error::config(
                    "optimizer.time_limit_ms",
                    "must be a positive number of milliseconds",
                ));
            }
        }
        if self.population == Some(0) {
            return Err(crate::Error::config(
                "optimizer.population",
                "must be at least 1",
            ));
        }
        self.mlotfwa_params().validate()?;
        self.fwa_params().validate()?;
        self.lotfwa_params().validate()?;
        self.pso_params().validate()?;
        self.gwo_params().validate()?;
        Ok(())
    }

    /// The limits of one solve: `generations`, plus the optional evaluation and time limits.
    pub fn limits(&self) -> Limits {
        Limits {
            max_generations: Some(self.generations),
            max_evaluations: self.max_evaluations,
            max_time: self
                .time_limit_ms
                .filter(|t| *t > 0.0 && t.is_finite())
                // beyond `Duration`'s range (~5.8e11 years) it is no limit at all
                .map(|t| Duration::try_from_secs_f64(t / 1000.0).unwrap_or(Duration::MAX)),
            target_cost: None,
        }
    }

    /// MLoTFWA's parameters.
    pub fn mlotfwa_params(&self) -> MlotfwaParams {
        MlotfwaParams {
            fireworks: self.population.unwrap_or(5),
            sparks: self.sparks,
            spark_min_fraction: self.spark_min_fraction,
            spark_max_fraction: self.spark_max_fraction,
            amplitude: self.amplitude,
            min_amplitude_init: self.min_amplitude_init,
            min_amplitude_final: self.min_amplitude_final,
            gaussian_init: self.gaussian_init,
            gaussian_final: self.gaussian_final,
            learning_rate: self.learning_rate,
            gaussian_as_percent: self.gaussian_as_percent,
            amplitude_cap: self.amplitude_cap,
            success_rate: self.success_rate,
            core_amplification: self.core_amplification,
            core_reduction: self.core_reduction,
            guided_sparks: self.guided_sparks,
            explosion: self.explosion,
            selection: self.selection,
            exploration_phase: self.exploration_phase,
        }
    }

    /// FWA's parameters.
    pub fn fwa_params(&self) -> FwaParams {
        FwaParams {
            fireworks: self.population.unwrap_or(5),
            sparks: self.sparks,
            spark_min_fraction: self.fwa_spark_min_fraction,
            spark_max_fraction: self.fwa_spark_max_fraction,
            amplitude: self.amplitude,
            gaussian_sparks: self.fwa_gaussian_sparks,
        }
    }

    /// LoTFWA's parameters.
    pub fn lotfwa_params(&self) -> LotfwaParams {
        LotfwaParams {
            fireworks: self.population.unwrap_or(5),
            sparks: self.sparks,
            amplification: self.lotfwa_amplification,
            reduction: self.lotfwa_reduction,
            guide_fraction: self.lotfwa_guide_fraction,
        }
    }

    /// PSO's parameters.
    pub fn pso_params(&self) -> PsoParams {
        PsoParams {
            particles: self.population.unwrap_or(50),
            inertia: self.pso_inertia,
            cognitive: self.pso_cognitive,
            social: self.pso_social,
            max_velocity: self.pso_max_velocity,
        }
    }

    /// GWO's parameters.
    pub fn gwo_params(&self) -> GwoParams {
        GwoParams {
            wolves: self.population.unwrap_or(50),
            convergence: self.gwo_convergence,
            balance: self.gwo_balance,
        }
    }
}

/// The section as the parameters of [`crate::optim::build`].
impl Settings for OptimizerConfig {
    fn validate(&self) -> crate::Result<()> {
        OptimizerConfig::validate(self)
    }
    fn mlotfwa_params(&self) -> MlotfwaParams {
        OptimizerConfig::mlotfwa_params(self)
    }
    fn fwa_params(&self) -> FwaParams {
        OptimizerConfig::fwa_params(self)
    }
    fn lotfwa_params(&self) -> LotfwaParams {
        OptimizerConfig::lotfwa_params(self)
    }
    fn pso_params(&self) -> PsoParams {
        OptimizerConfig::pso_params(self)
    }
    fn gwo_params(&self) -> GwoParams {
        OptimizerConfig::gwo_params(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_papers_and_validate() {
        let c = OptimizerConfig::default();
        c.validate().unwrap();
        assert_eq!(c.algorithm, Algorithm::Mlotfwa);
        assert_eq!((c.sparks, c.generations), (50, 50));
        assert_eq!(c.mlotfwa_params().fireworks, 5);
        assert_eq!(c.pso_params().particles, 50);
        assert_eq!(
            (c.pso_inertia, c.pso_cognitive, c.pso_social),
            (0.707, 2.0, 2.0)
        );
    }

    #[test]
    fn toml_round_trip_and_unknown_fields() {
        let c: OptimizerConfig = toml::from_str("algorithm = \"pso\"\npopulation = 30\n").unwrap();
        assert_eq!(c.algorithm, Algorithm::Pso);
        assert_eq!(c.pso_params().particles, 30);
        let s = toml::to_string(&c).unwrap();
        let back: OptimizerConfig = toml::from_str(&s).unwrap();
        assert_eq!(back, c);
        assert!(toml::from_str::<OptimizerConfig>("sparkz = 3").is_err());
        assert!(toml::from_str::<OptimizerConfig>("algorithm = \"de\"").is_err());
    }

    #[test]
    fn removed_keys_are_refused_by_name() {
        // Retired with their variants: the success schedule, the scaling
        // Gaussian spark and the ziggurat Lévy sampler are the only forms.
        for (key, value) in [
            ("amplitude_schedule", "\"success\""),
            ("gaussian_mutation", "\"scale\""),
            ("levy_sampler", "\"ziggurat\""),
        ] {
            let e = toml::from_str::<OptimizerConfig>(&format!("{key} = {value}")).unwrap_err();
            let message = e.to_string();
            assert!(
                message.contains(&format!("unknown field `{key}`")),
                "{message}"
            );
        }
    }

    #[test]
    fn bad_values_name_their_field() {
        let c = OptimizerConfig {
            learning_rate: 1.5,
            ..OptimizerConfig::default()
        };
        match c.validate() {
            Err(crate::Error::Config { field, .. }) => assert_eq!(field, "optimizer.learning_rate"),
            other => panic!("{other:?}"),
        }
        let c = OptimizerConfig {
            generations: 0,
            ..OptimizerConfig::default()
        };
        assert!(matches!(c.validate(), Err(crate::Error::Config { .. })));
    }
}
