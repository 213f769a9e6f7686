//! `cargo run --release -p atb-aou --example time_read FILE...`: mean read time.
fn main() {
    for p in std::env::args().skip(1) {
        let Ok(b) = std::fs::read(&p) else { continue };
        let n = 200;
        let t = std::time::Instant::now();
        for _ in 0..n {
            let _ = std::hint::black_box(atb_aou::read(&b));
        }
        let dt = t.elapsed().as_secs_f64() / n as f64;
        println!(
            "{p}: {:.3} ms, {:.0} MB/s",
            dt * 1e3,
            b.len() as f64 / dt / 1e6
        );
    }
}
