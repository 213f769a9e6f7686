//! The time-history (.tNN) reader on arbitrary bytes.
#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = atb_aou::read_time_histories(data, "fuzz.t31");
});
