//! `urdyn simulate --tau-file` rows on arbitrary text: rows or a one-line error, never a panic;
//! accepted rows have nv + 1 finite values and non-decreasing times.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(rows) = urdyn_cli::simulate::parse_tau_rows(text, "fuzz", 2) {
        let mut last = f64::NEG_INFINITY;
        for (t, tau) in rows {
            assert!(t.is_finite() && t >= last);
            assert_eq!(tau.len(), 2);
            assert!(tau.iter().all(|x| x.is_finite()));
            last = t;
        }
    }
});
