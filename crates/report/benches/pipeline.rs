//! The checks and a full report (in memory) per corpus file, with the same
//! line-counting floor as the reader bench. Figures in docs/benchmarks.md.

use std::path::PathBuf;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};

fn corpus() -> Option<PathBuf> {
    let dir = std::env::var_os("ATB_CORPUS")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/atb/corpus")
        });
    dir.is_dir().then_some(dir)
}

fn bench(c: &mut Criterion) {
    let mut files: Vec<(String, PathBuf)> = vec![(
        "demo".into(),
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/rear-impact-demo.aou"),
    )];
    if let Some(d) = corpus() {
        for f in [
            "sled/sledout.aou",
            "2657/2657_4.aou",
            "2589/2589_10.aou",
            "2496/2496_2.aou",
        ] {
            files.push((f.into(), d.join(f)));
        }
    }
    let mut g = c.benchmark_group("pipeline");
    for (name, path) in files {
        let Ok(bytes) = std::fs::read(&path) else {
            continue;
        };
        let Ok(file) = atb_aou::read_path(&path) else {
            continue;
        };
        g.bench_with_input(
            BenchmarkId::new("line_count_floor", &name),
            &bytes,
            |b, bytes| b.iter(|| memchr::memchr_iter(b'\n', std::hint::black_box(bytes)).count()),
        );
        g.bench_with_input(BenchmarkId::new("checks", &name), &file, |b, file| {
            b.iter(|| atb_checks::audit(file, &Default::default()).items.len())
        });
        g.bench_with_input(
            BenchmarkId::new("full_report_in_memory", &name),
            &(bytes.clone(), path.clone()),
            |b, (bytes, path)| {
                b.iter(|| {
                    let f = atb_aou::read_path(path).map(|f| {
                        atb_report::analysis::analyse(f, bytes, "x.aou", &Default::default())
                    });
                    f.map(|a| atb_report::build(&a).0.len()).unwrap_or(0)
                })
            },
        );
    }
    g.finish();
}

/// Every corpus `.aou` read, audited and reported, on a pool of one thread
/// and of two: the batch `report DIR` does (issue 12).
fn batch(c: &mut Criterion) {
    use rayon::prelude::*;
    let files = atb_testkit::corpus_files(&["aou"]);
    if files.is_empty() {
        return;
    }
    let mut g = c.benchmark_group("batch");
    g.sample_size(10);
    for threads in [1usize, 2] {
        let Ok(pool) = rayon::ThreadPoolBuilder::new().num_threads(threads).build() else {
            continue;
        };
        g.bench_with_input(
            BenchmarkId::new("check_corpus", threads),
            &files,
            |b, files| {
                b.iter(|| {
                    pool.install(|| {
                        files
                            .par_iter()
                            .filter_map(|p| atb_aou::read_path(p).ok())
                            .map(|f| atb_checks::audit(&f, &Default::default()).items.len())
                            .sum::<usize>()
                    })
                })
            },
        );
        g.bench_with_input(
            BenchmarkId::new("report_corpus", threads),
            &files,
            |b, files| {
                b.iter(|| {
                    pool.install(|| {
                        files
                            .par_iter()
                            .filter_map(|p| {
                                let bytes = std::fs::read(p).ok()?;
                                let f = atb_aou::read_path(p).ok()?;
                                let a = atb_report::analysis::analyse(
                                    f,
                                    &bytes,
                                    "x.aou",
                                    &Default::default(),
                                );
                                Some(atb_report::build(&a).0.len())
                            })
                            .sum::<usize>()
                    })
                })
            },
        );
    }
    g.finish();
}

criterion_group!(benches, bench, batch);
criterion_main!(benches);
