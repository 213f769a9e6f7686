//! Reading speed of every corpus file, against a line-counting pass over the
//! same bytes (memchr) as the floor. Figures go to docs/benchmarks.md.

use std::path::PathBuf;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};

fn corpus() -> Option<PathBuf> {
    let dir = std::env::var_os("ATB_CORPUS")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/atb/corpus")
        });
    dir.is_dir().then_some(dir)
}

fn bench(c: &mut Criterion) {
    let Some(dir) = corpus() else {
        eprintln!("NOTICE: no corpus; nothing to benchmark");
        return;
    };
    let mut g = c.benchmark_group("read");
    for rel in [
        "sled/sledout.aou",
        "2657/2657_4.aou",
        "2589/2589_10.aou",
        "2496/2496_2.aou",
    ] {
        let Ok(bytes) = std::fs::read(dir.join(rel)) else {
            continue;
        };
        g.throughput(Throughput::Bytes(bytes.len() as u64));
        g.bench_with_input(BenchmarkId::new("aou", rel), &bytes, |b, bytes| {
            b.iter(|| atb_aou::read(std::hint::black_box(bytes)).map(|f| f.segments.len()))
        });
        g.bench_with_input(
            BenchmarkId::new("line_count_floor", rel),
            &bytes,
            |b, bytes| b.iter(|| memchr::memchr_iter(b'\n', std::hint::black_box(bytes)).count()),
        );
    }
    if let Ok(bytes) = std::fs::read(dir.join("2657/2657_4.t31")) {
        g.throughput(Throughput::Bytes(bytes.len() as u64));
        g.bench_with_input(
            BenchmarkId::new("tnn", "2657/2657_4.t31"),
            &bytes,
            |b, bytes| {
                b.iter(|| {
                    atb_aou::read_time_histories(std::hint::black_box(bytes), "2657_4.t31")
                        .0
                        .len()
                })
            },
        );
        g.bench_with_input(
            BenchmarkId::new("line_count_floor", "2657/2657_4.t31"),
            &bytes,
            |b, bytes| b.iter(|| memchr::memchr_iter(b'\n', std::hint::black_box(bytes)).count()),
        );
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
