//! `modelDescription.xml` (FMI 3.0): co-simulation only, with the units, the variables of
//! [`super::variables`] and the model structure fmpy's validator and the standard require
//! (every output listed once; outputs and calculated parameters as initial unknowns).

use std::fmt::Write;

use super::variables::{Causality, Start, Type, UNITS, Variable};

/// The FMU's `modelIdentifier`: the binary is `binaries/x86_64-linux/railslip.so`.
pub const MODEL_IDENTIFIER: &str = "railslip";

/// Log categories the FMU reports under: name and meaning.
pub const LOG_CATEGORIES: [(&str, &str); 2] = [
    (
        "logStatusError",
        "every error status with its reason; reported whether debug logging is on or not",
    ),
    (
        "logEvents",
        "configuration at instantiation and friction or speed commands applied (debug logging)",
    ),
];

/// What the description needs besides the variables.
#[derive(Debug, Clone)]
pub struct Header {
    /// Model name (`railslip <scenario>`).
    pub model_name: String,
    /// One line on the model.
    pub description: String,
    /// The token `fmi3Instantiate…` must be given.
    pub instantiation_token: String,
    /// The internal step h, s.
    pub step_s: f64,
    /// The default experiment's stop time, s (the scenario's whole run).
    pub stop_time_s: f64,
}

/// Escapes text for an XML attribute.
fn attr(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// An f64 as XML's `xs:double` reads it back to the same bits (Rust's shortest round trip).
fn double(x: f64) -> String {
    format!("{x:?}")
}

/// The model description of the FMU.
pub fn model_description(header: &Header, variables: &[Variable]) -> String {
    let mut x = String::new();
    // NOTE: writing to a String cannot fail; the results are ignored for that reason.
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<fmiModelDescription fmiVersion="3.0" modelName="{}" description="{}" instantiationToken="{}" generationTool="railslip {}" variableNamingConvention="structured">"#,
        attr(&header.model_name),
        attr(&header.description),
        attr(&header.instantiation_token),
        env!("CARGO_PKG_VERSION"),
    );
    let _ = writeln!(
        x,
        r#"  <CoSimulation modelIdentifier="{MODEL_IDENTIFIER}" canHandleVariableCommunicationStepSize="true" fixedInternalStepSize="{}" canGetAndSetFMUState="false" canSerializeFMUState="false" hasEventMode="false"/>"#,
        double(header.step_s)
    );
    x.push_str("  <UnitDefinitions>\n");
    for (name, [kg, m, s], factor) in UNITS {
        let mut base = String::new();
        for (unit, exp) in [("kg", kg), ("m", m), ("s", s)] {
            if exp != 0 {
                let _ = write!(base, r#" {unit}="{exp}""#);
            }
        }
        if factor != 1.0 {
            let _ = write!(base, r#" factor="{}""#, double(factor));
        }
        let _ = writeln!(
            x,
            r#"    <Unit name="{}"><BaseUnit{base}/></Unit>"#,
            attr(name)
        );
    }
    x.push_str("  </UnitDefinitions>\n  <LogCategories>\n");
    for (name, what) in LOG_CATEGORIES {
        let _ = writeln!(
            x,
            r#"    <Category name="{name}" description="{}"/>"#,
            attr(what)
        );
    }
    x.push_str("  </LogCategories>\n");
    let _ = writeln!(
        x,
        r#"  <DefaultExperiment startTime="0" stopTime="{}" stepSize="{}"/>"#,
        double(header.stop_time_s),
        double(header.step_s)
    );
    x.push_str("  <ModelVariables>\n");
    for v in variables {
        let causality = match v.causality {
            Causality::Independent => "independent",
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
        };
        let _ = write!(
            x,
            r#"    <{} name="{}" valueReference="{}" description="{}" causality="{causality}" variability="{}""#,
            v.ty.xml(),
            attr(&v.name),
            v.vr,
            attr(&v.description),
            v.variability,
        );
        if let Some(unit) = v.unit {
            let _ = write!(x, r#" unit="{}""#, attr(unit));
        }
        if let Some((min, max)) = v.range {
            let _ = write!(x, r#" min="{}" max="{}""#, double(min), double(max));
        }
        if let Start::Float(s) = v.start {
            debug_assert_eq!(v.ty, Type::Float64);
            let _ = write!(x, r#" start="{}""#, double(s));
        }
        x.push_str("/>\n");
    }
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    for v in variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
    {
        let _ = writeln!(x, r#"    <Output valueReference="{}"/>"#, v.vr);
    }
    for v in variables.iter().filter(|v| {
        matches!(
            v.causality,
            Causality::Output | Causality::CalculatedParameter
        )
    }) {
        let _ = writeln!(x, r#"    <InitialUnknown valueReference="{}"/>"#, v.vr);
    }
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn attributes_are_escaped() {
        assert_eq!(attr(r#"a<b & "c"'"#), "a&lt;b &amp; &quot;c&quot;&apos;");
    }

    #[test]
    fn doubles_read_back_to_the_same_bits() {
        for x in [5e-5, 0.3, 0.22, 1.0 / 3.6, 50.0] {
            assert_eq!(double(x).parse::<f64>().unwrap().to_bits(), x.to_bits());
        }
    }
}
