//! A sweep's cases: the Cartesian product of `--param KEY=V1,V2,…` over a base scenario, in
//! a fixed order (the last parameter varies fastest), each with a stable case number.

use crate::run::RunPlan;
use crate::scenario::{Memo, Scenario};
use crate::show::excerpt;
use crate::{HostError, limits};

/// The pseudo-key that sweeps the base scenario itself.
pub const SCENARIO_KEY: &str = "scenario";

/// One swept parameter and its values, as given.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Param {
    /// Scenario key or `model.<path>`.
    pub key: String,
    /// Values as text.
    pub values: Vec<String>,
}

impl Param {
    /// Parses `KEY=V1,V2,…`.
    ///
    /// # Errors
    ///
    /// [`HostError::Usage`] without `=`, with an empty key or an empty value.
    pub fn parse(arg: &str) -> Result<Self, HostError> {
        let (key, values) = arg.split_once('=').ok_or_else(|| {
            HostError::Usage(format!("--param `{}`: expected KEY=V1,V2,…", excerpt(arg)))
        })?;
        let values: Vec<String> = values.split(',').map(|v| v.trim().to_string()).collect();
        if key.trim().is_empty() || values.iter().any(String::is_empty) {
            return Err(HostError::Usage(format!(
                "--param `{}`: empty key or value",
                excerpt(arg)
            )));
        }
        Ok(Self {
            key: key.trim().to_string(),
            values,
        })
    }
}

/// One case: its number and its parameter values.
#[derive(Debug, Clone)]
pub struct Case {
    /// 0-based position in the product.
    pub id: usize,
    /// (key, value) per swept parameter.
    pub values: Vec<(String, String)>,
    /// The scenario with them applied.
    pub scenario: Scenario,
}

/// Every case of the product, each scenario checked up front (so a bad value fails the
/// sweep before any case runs).
///
/// Each value is checked once, not once per case that has it: the key, its type and range
/// ([`Scenario::setting`]), and a `scenario=` value resolved. What a case adds is checked
/// per case: the checks between keys and the core's, and the run against the limits. The
/// `[model]` parameters are built once per combination of what they depend on
/// ([`Memo`]).
///
/// # Errors
///
/// The first bad key or value (in the order given), a duplicate key, a product beyond
/// the case limit, or the first case (in case order) that fails its checks.
pub fn cases(base: &Scenario, params: &[Param]) -> Result<Vec<Case>, HostError> {
    for (i, p) in params.iter().enumerate() {
        if params[..i].iter().any(|q| q.key == p.key) {
            return Err(HostError::Usage(format!(
                "--param {} given twice",
                excerpt(&p.key)
            )));
        }
    }
    let counts: Vec<String> = params.iter().map(|p| p.values.len().to_string()).collect();
    let total = params
        .iter()
        .try_fold(1_usize, |n, p| n.checked_mul(p.values.len()));
    limits::CASES
        .check(
            total.map_or(f64::INFINITY, |n| n as f64),
            &format!("the sweep of {} values", counts.join(" x ")),
            "sweep fewer values",
        )
        .map_err(HostError::Usage)?;
    let total = total.unwrap_or(0);
    // NOTE: `scenario=NAME|FILE` swaps the base itself, so one sweep can cover several
    // built-ins (the paper-scenario benchmark does); it applies before the other keys.
    let mut bases = Vec::new();
    let mut settings = Vec::with_capacity(params.len());
    for p in params {
        if p.key == SCENARIO_KEY {
            bases = p
                .values
                .iter()
                .map(|v| Scenario::resolve(v))
                .collect::<Result<_, _>>()?;
            settings.push(Vec::new());
        } else {
            settings.push(
                p.values
                    .iter()
                    .map(|v| Scenario::setting(&p.key, v))
                    .collect::<Result<Vec<_>, _>>()?,
            );
        }
    }
    let mut memo = Memo::new();
    let mut out = Vec::with_capacity(total);
    let mut pick = vec![0; params.len()];
    for id in 0..total {
        let mut rest = id;
        for (slot, p) in pick.iter_mut().zip(params).rev() {
            *slot = rest % p.values.len();
            rest /= p.values.len();
        }
        let values: Vec<(String, String)> = params
            .iter()
            .zip(&pick)
            .map(|(p, &i)| (p.key.clone(), p.values[i].clone()))
            .collect();
        let mut case_base = base;
        let mut applied = Vec::with_capacity(params.len());
        for ((p, s), &i) in params.iter().zip(&settings).zip(&pick) {
            if p.key == SCENARIO_KEY {
                case_base = &bases[i];
            } else {
                applied.push(&s[i]);
            }
        }
        let mut scenario = case_base.with_settings(&applied, &mut memo)?;
        // NOTE: every case's run is checked against the limits here, before any case runs.
        let p = &scenario.params;
        RunPlan::new(&scenario, (p.start_m, p.speed_mps), None, None, false)?;
        scenario.name = format!("{}#{id}", scenario.name);
        out.push(Case {
            id,
            values,
            scenario,
        });
    }
    Ok(out)
}

/// The cases of shard `index` of `count`: case ids ≡ index (mod count), so shards are
/// balanced whatever the product's shape.
pub fn shard(cases: Vec<Case>, index: usize, count: usize) -> Vec<Case> {
    cases
        .into_iter()
        .filter(|c| c.id % count == index)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_product_is_ordered_and_applied() {
        let base = Scenario::resolve("paper-240m").unwrap();
        let params = [
            Param::parse("speed_kmh=45,50,55").unwrap(),
            Param::parse("model.wagon.wedge.mu=0.3,0.4").unwrap(),
        ];
        let c = cases(&base, &params).unwrap();
        assert_eq!(c.len(), 6);
        assert_eq!(c[1].values[0].1, "45");
        assert_eq!(c[1].values[1].1, "0.4");
        assert_eq!(c[2].values[0].1, "50");
        assert_eq!(c[5].scenario.params.wagon.wedge.mu, 0.4);
        assert_eq!(c[5].scenario.params.speed_mps, 55.0 / 3.6);
        let s: Vec<usize> = shard(c, 1, 4).iter().map(|c| c.id).collect();
        assert_eq!(s, [1, 5]);
        let c = cases(
            &base,
            &[Param::parse("scenario=paper-420m,paper-240m-worn").unwrap()],
        )
        .unwrap();
        assert_eq!(c[0].scenario.params.curve.radius_m, 420.0);
        assert_eq!(c[1].scenario.spec.wheel_profile, "worn");
    }

    #[test]
    fn bad_params_fail_before_anything_runs() {
        let base = Scenario::resolve("paper-240m").unwrap();
        assert!(Param::parse("speed_kmh").is_err());
        assert!(Param::parse("speed_kmh=50,").is_err());
        let e = cases(&base, &[Param::parse("raduis_m=200").unwrap()]).unwrap_err();
        assert!(e.to_string().contains("radius_m"), "{e}");
        let e = cases(&base, &[Param::parse("radius_m=-1").unwrap()]).unwrap_err();
        assert!(e.to_string().contains("out of range"), "{e}");
    }

    #[test]
    fn a_case_has_the_parameters_of_its_keys_set_one_by_one() {
        let base = Scenario::resolve("paper-240m").unwrap();
        let params = [
            Param::parse("load=loaded,tare").unwrap(),
            Param::parse("speed_kmh=45,60").unwrap(),
            Param::parse("model.wagon.wedge.mu=0.3,0.4").unwrap(),
            Param::parse("model.curve.cant_base_m=1.1,1.2").unwrap(),
            Param::parse("saturation=wheel,point").unwrap(),
        ];
        let c = cases(&base, &params).unwrap();
        assert_eq!(c.len(), 32);
        for case in &c {
            let mut one_by_one = base.clone();
            for (k, v) in &case.values {
                one_by_one = one_by_one.with(k, v).unwrap();
            }
            assert_eq!(case.scenario.params, one_by_one.params, "{:?}", case.values);
            assert_eq!(case.scenario.spec, one_by_one.spec, "{:?}", case.values);
        }
    }

    #[test]
    fn a_case_is_checked_with_all_its_keys_set() {
        // NOTE: mu_s = 0.1 alone is below the base's mu_k (0.22); with mu_k = 0.05 it is not.
        let base = Scenario::resolve("paper-240m").unwrap();
        let params = [
            Param::parse("mu_s=0.1").unwrap(),
            Param::parse("mu_k=0.05").unwrap(),
        ];
        let c = cases(&base, &params).unwrap();
        assert_eq!(c[0].scenario.spec.mu_s, 0.1);
        let e = cases(&base, &[Param::parse("mu_s=0.1").unwrap()]).unwrap_err();
        assert!(
            e.to_string().contains("kinetic friction cannot exceed"),
            "{e}"
        );
    }

    /// Regression (fuzz corpus `sweep_params`, `crash-case-origin`): a case's error named
    /// all its settings in full, eight `--param KEY=VALUE` of up to a hundred characters.
    #[test]
    fn a_case_of_many_long_settings_is_refused_in_one_short_line() {
        let base = Scenario::resolve("paper-240m").unwrap();
        let long = "A".repeat(300);
        let mut params: Vec<Param> = (0..7)
            .map(|i| Param::parse(&format!("model.wagon.{long}{i}=1.{long}")).unwrap())
            .collect();
        params.insert(0, Param::parse("speed_kmh=45,50").unwrap());
        let e = cases(&base, &params).unwrap_err().to_string();
        assert!(e.chars().count() < 300 && !e.contains('\n'), "{e}");
        assert!(e.starts_with("--param model.wagon.AAA"), "{e}");
        // An error of the whole case names the case's settings, cut.
        let text_keys = [
            "wheel_profile",
            "rail_profile",
            "rail_profile_high",
            "rail_profile_low",
        ];
        let params: Vec<Param> = std::iter::once("speed_kmh=1e-4".to_string())
            .chain(text_keys.iter().map(|k| format!("{k}={long}")))
            .map(|p| Param::parse(&p).unwrap())
            .collect();
        let e = cases(&base, &params).unwrap_err().to_string();
        assert!(e.chars().count() < 300 && !e.contains('\n'), "{e}");
        assert!(
            e.starts_with("--param speed_kmh=1e-4 --param wheel_profile=AAA"),
            "{e}"
        );
    }

    /// Regression (fuzz corpus `sweep_params`): a key of hundreds of characters was
    /// quoted whole, in the origin and the key, making a refusal of any length.
    #[test]
    fn long_keys_and_values_are_quoted_cut() {
        let base = Scenario::resolve("paper-240m").unwrap();
        let long = "A".repeat(300);
        for arg in [
            format!("{long}=1"),
            format!("speed_kmh={long}"),
            format!("direction={long}"),
            format!("model.{long}=1"),
            format!("model.wagon.{long}=1"),
            format!("scenario={long}"),
            long.clone(),
        ] {
            let e = match Param::parse(&arg) {
                Ok(p) => cases(&base, &[p]).unwrap_err(),
                Err(e) => e,
            }
            .to_string();
            assert!(e.chars().count() < 250 && !e.contains('\n'), "{e}");
        }
    }

    #[test]
    fn a_product_beyond_the_case_limit_is_refused_before_it_is_built() {
        let base = Scenario::resolve("paper-240m").unwrap();
        let values: Vec<String> = (0..1000).map(|i| format!("{}", 40 + i % 50)).collect();
        let arg = |k: &str| Param::parse(&format!("{k}={}", values.join(","))).unwrap();
        let params = [
            arg("speed_kmh"),
            arg("cant_mm"),
            arg("model.wagon.wedge.mu"),
        ];
        let e = cases(&base, &params).unwrap_err().to_string();
        assert!(
            e.contains("1000 x 1000 x 1000") && e.contains("RAILSLIP_MAX_CASES"),
            "{e}"
        );
        let huge: Vec<Param> = (0..8)
            .map(|i| Param::parse(&format!("model.p{i}={}", values.join(","))).unwrap())
            .collect();
        let e = cases(&base, &huge).unwrap_err().to_string();
        assert!(e.contains("needs inf cases"), "{e}");
    }
}
