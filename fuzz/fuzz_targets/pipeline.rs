//! The whole pipeline in memory: read → checks (with dynamics) → report files.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    if let Ok(file) = atb_aou::read(data) {
        let a = atb_report::analysis::analyse(file, data, "fuzz.aou", &Default::default());
        let files = atb_report::build(&a);
        assert!(files.0.iter().any(|(p, _)| p.ends_with("index.html")));
    }
});
