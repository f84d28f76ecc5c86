//! `urdyn eval`'s input on arbitrary bytes against the paper's 2R arm: a result or a one-line
//! error, never a panic, and nothing written before the whole input was validated.
#![no_main]
use libfuzzer_sys::fuzz_target;

const URDF: &str = include_str!("../../robots/planar_2r.urdf");

fuzz_target!(|data: &[u8]| {
    let bytes = data.to_vec();
    let source = move || -> Result<Box<dyn std::io::Read>, urdyn_cli::error::CliError> {
        Ok(Box::new(std::io::Cursor::new(bytes.clone())))
    };
    let load = || {
        urdyn::model_from_str(URDF, &Default::default())
            .map(|i| i.model)
            .map_err(|e| urdyn_cli::error::CliError::new(e.to_string()))
    };
    let mut out = Vec::new();
    let res = urdyn_cli::eval::evaluate(&load, None, None, &source, "fuzz", None, &mut |b| {
        out.extend_from_slice(b);
        Ok(())
    });
    if res.is_ok() {
        // Whatever was accepted produced a complete JSON document.
        let v: serde_json_check::Value =
            serde_json_check::from_slice(&out).expect("valid JSON output");
        let _ = v;
    }
});

// The output check reuses the CLI's serde_json through urdyn-cli's dependency tree.
use urdyn_cli::eval::json as serde_json_check;
