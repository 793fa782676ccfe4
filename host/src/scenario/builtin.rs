//! The built-in scenarios: one per case of the paper (§3, §4), all at 50 km/h on 1065 mm
//! gauge with the new profile unless named.

use super::friction_table::kinetic_for;
use super::spec::Spec;

/// A built-in scenario: its name, what it reproduces, and its keys.
#[derive(Debug, Clone)]
pub struct Builtin {
    /// The name `railslip run` takes.
    pub name: String,
    /// The paper case it reproduces.
    pub note: String,
    /// Its keys.
    pub spec: Spec,
}

fn case(name: &str, note: &str, edit: impl FnOnce(&mut Spec)) -> Builtin {
    let mut spec = Spec::paper_240m();
    edit(&mut spec);
    Builtin {
        name: name.into(),
        note: note.into(),
        spec,
    }
}

/// Every built-in scenario, in the paper's order.
pub fn all() -> Vec<Builtin> {
    let mut v = vec![
        case(
            "paper-240m",
            "§3: R 240 m, 65 mm cant, 50 m transitions, 100 m curve, μs 0.3, μk 0.22",
            |_| {},
        ),
        case(
            "paper-420m",
            "§4.1: R 420 m, otherwise as paper-240m",
            |s| {
                s.radius_m = 420.0;
            },
        ),
        case("paper-240m-cant75", "§4.2: 75 mm cant", |s| {
            s.cant_mm = 75.0
        }),
        case("paper-240m-cant90", "§4.2: 90 mm cant", |s| {
            s.cant_mm = 90.0
        }),
    ];
    for mu_s in [0.5, 0.4, 0.3, 0.2, 0.1] {
        let mu_k = kinetic_for(mu_s);
        v.push(case(
            &format!("paper-420m-mus{mu_s}"),
            &format!("§4.3: R 420 m, μs {mu_s}, μk {mu_k:.4} from Table 2"),
            |s| {
                s.radius_m = 420.0;
                s.mu_s = mu_s;
                s.mu_k = mu_k;
            },
        ));
    }
    for mu_k in [0.25, 0.28, 0.29] {
        v.push(case(
            &format!("paper-240m-muk{mu_k}"),
            &format!("§4.4: μs 0.3, μk {mu_k}"),
            |s| s.mu_k = mu_k,
        ));
    }
    v.push(case("paper-240m-worn", "§4.5: worn wheel profile", |s| {
        s.wheel_profile = "worn".into()
    }));
    v
}

/// The built-in named `name`.
pub fn find(name: &str) -> Option<Builtin> {
    all().into_iter().find(|b| b.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_of_the_issue_is_complete() {
        let names: Vec<String> = all().into_iter().map(|b| b.name).collect();
        for n in [
            "paper-240m",
            "paper-420m",
            "paper-240m-cant75",
            "paper-240m-cant90",
            "paper-420m-mus0.5",
            "paper-420m-mus0.4",
            "paper-420m-mus0.3",
            "paper-420m-mus0.2",
            "paper-420m-mus0.1",
            "paper-240m-muk0.25",
            "paper-240m-muk0.28",
            "paper-240m-muk0.29",
            "paper-240m-worn",
        ] {
            assert!(names.iter().any(|x| x == n), "missing {n}");
        }
        assert_eq!(names.len(), 13);
        let w = find("paper-240m-worn").unwrap().spec;
        assert_eq!(w.wheel_profile, "worn");
        let m = find("paper-420m-mus0.2").unwrap().spec;
        assert_eq!((m.radius_m, m.mu_s), (420.0, 0.2));
        assert!((m.mu_k - kinetic_for(0.2)).abs() < 1e-15);
    }
}
