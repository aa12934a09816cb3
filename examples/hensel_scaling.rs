//! Time and memory of the Hensel construction of the paper's cluster factor (Example 1)
//! against the order k, in f64, MPFR-256 and Q, with the fitted exponent of `time ∝ k^e`.
//!
//! ```sh
//! cargo run --release --example hensel_scaling            # default orders
//! cargo run --release --example hensel_scaling -- f64 10,20,40
//! cargo run --release --example hensel_scaling -- q 10,20 --json   # one JSON object per line
//! ```
//!
//! Memory is measured twice:
//! - by a counting global allocator: the peak of live Rust-heap bytes during one lift (above
//!   the live bytes before it) and the number of allocations. GMP and MPFR call `malloc`
//!   themselves, so their limbs are not counted: the figure is exact for f64 and a lower
//!   bound (the vectors and term arrays) for MPFR and Q;
//! - on Linux, by the process's peak resident set size during the lift (`VmHWM` of
//!   `/proc/self/status`, reset through `/proc/self/clear_refs` after the allocator has
//!   returned its free memory), which counts every allocation, GMP's included, and the
//!   allocator's own overhead.
//!
//! `terms` is the number of terms of the lifted factors.

use hensel_lab::algorithms::hensel::hensel_lift;
use hensel_lab::domain::{
    ConvertExact, F64Field, MpfrField, NumericField, RationalField, ZeroTest,
};
use hensel_lab::poly::MultiPoly;
use hensel_lab::study::example1::{PARAMS, cbar, cluster_split_inputs, printed_centre};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

struct Counting;
static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);
static COUNT: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        let live = LIVE.fetch_add(l.size(), Ordering::Relaxed) + l.size();
        PEAK.fetch_max(live, Ordering::Relaxed);
        COUNT.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        LIVE.fetch_sub(l.size(), Ordering::Relaxed);
        unsafe { System.dealloc(p, l) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// One measurement of one order.
struct Row {
    k: u32,
    /// The median of the runs, in seconds.
    seconds: f64,
    /// The peak of live Rust-heap bytes.
    peak_heap: usize,
    allocations: usize,
    /// The peak resident set size above the one before the lift, in bytes (Linux only).
    peak_rss: Option<usize>,
    terms: usize,
    /// The sum of the factors' degrees in X.
    x_degree: usize,
}

/// A field of `/proc/self/status` in bytes (given in kB there).
fn status_bytes(field: &str) -> Option<usize> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with(field))?;
    let kb: usize = line[field.len()..]
        .trim()
        .trim_end_matches("kB")
        .trim()
        .parse()
        .ok()?;
    Some(kb * 1024)
}

/// Returns the allocator's free memory to the system and resets the peak resident set size
/// to the current one; that size, when the system supports it.
fn reset_peak_rss() -> Option<usize> {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    {
        unsafe extern "C" {
            fn malloc_trim(pad: usize) -> i32;
        }
        // SAFETY: glibc's malloc_trim only releases free memory
        unsafe {
            malloc_trim(0);
        }
    }
    std::fs::write("/proc/self/clear_refs", "5").ok()?;
    status_bytes("VmRSS:")
}

fn measure<F: NumericField + ConvertExact>(
    field: &F,
    base: &MultiPoly<MpfrField>,
    ks: &[u32],
    test: &ZeroTest,
) -> Vec<Row> {
    let (p, g) = cluster_split_inputs(field, base).unwrap();
    let x_degree = g.iter().map(|g| g.degree().unwrap_or(0)).sum();
    ks.iter()
        .map(|&k| {
            let mut times = Vec::new();
            let (mut peak, mut count, mut rss, mut terms) = (0, 0, None, 0);
            let reps = 3;
            for _ in 0..reps {
                let rss0 = reset_peak_rss();
                let before = LIVE.load(Ordering::Relaxed);
                PEAK.store(before, Ordering::Relaxed);
                let c0 = COUNT.load(Ordering::Relaxed);
                let t = Instant::now();
                let lift = hensel_lift(&p, "X", &PARAMS, &g, k, test).unwrap();
                times.push(t.elapsed().as_secs_f64());
                peak = PEAK.load(Ordering::Relaxed) - before;
                count = COUNT.load(Ordering::Relaxed) - c0;
                rss = rss0.and_then(|r0| Some(status_bytes("VmHWM:")?.saturating_sub(r0)));
                terms = lift.factors.iter().map(|f| f.len()).sum();
                drop(std::hint::black_box(lift));
                if times[0] > 5.0 {
                    break;
                }
            }
            times.sort_by(f64::total_cmp);
            Row {
                k,
                seconds: times[times.len() / 2],
                peak_heap: peak,
                allocations: count,
                peak_rss: rss,
                terms,
                x_degree,
            }
        })
        .collect()
}

/// Least-squares slope of log(t) against log(k).
fn exponent(rows: &[Row], pick: impl Fn(&Row) -> f64) -> f64 {
    let pts: Vec<(f64, f64)> = rows
        .iter()
        .map(|r| ((r.k as f64).ln(), pick(r).max(1e-12).ln()))
        .collect();
    let n = pts.len() as f64;
    let (sx, sy) = pts.iter().fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
    let (mx, my) = (sx / n, sy / n);
    let num: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let den: f64 = pts.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
    num / den
}

fn report(name: &str, rows: &[Row], json: bool) {
    let mib = |b: usize| b as f64 / (1 << 20) as f64;
    for r in rows {
        if json {
            let rss = r.peak_rss.map_or("null".to_string(), |b| b.to_string());
            println!(
                "{{\"field\": \"{name}\", \"k\": {}, \"seconds\": {:e}, \"peak_heap_bytes\": {}, \"peak_rss_bytes\": {rss}, \"allocations\": {}, \"terms\": {}, \"x_degree\": {}, \"threads\": {}}}",
                r.k,
                r.seconds,
                r.peak_heap,
                r.allocations,
                r.terms,
                r.x_degree,
                rayon::current_num_threads()
            );
        } else {
            let rss = r
                .peak_rss
                .map_or("–".to_string(), |b| format!("{:.1} MiB", mib(b)));
            println!(
                "{name}\tk={}\t{:.4} s\tpeak heap {:.1} MiB\tpeak RSS {rss}\t{} allocations\t{} terms",
                r.k,
                r.seconds,
                mib(r.peak_heap),
                r.allocations,
                r.terms
            );
        }
    }
    if rows.len() >= 2 && !json {
        println!(
            "{name}\tfitted exponent: time ~ k^{:.2}, peak heap ~ k^{:.2}",
            exponent(rows, |r| r.seconds),
            exponent(rows, |r| r.peak_heap as f64)
        );
    }
}

fn main() {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let json = args.iter().any(|a| a == "--json");
    args.retain(|a| a != "--json");
    let only = args.first().cloned();
    let ks_arg: Option<Vec<u32>> = args
        .get(1)
        .map(|s| s.split(',').map(|k| k.parse().expect("orders")).collect());
    let base = cbar(256, &printed_centre(), 1e-10).unwrap();
    let run = |name: &str| only.as_deref().is_none_or(|o| o == name);
    if run("f64") {
        let ks = ks_arg.clone().unwrap_or(vec![5, 10, 20, 40]);
        report(
            "f64",
            &measure(&F64Field, &base, &ks, &ZeroTest::rounding(&F64Field, 64.0)),
            json,
        );
    }
    if run("mpfr256") {
        let m = MpfrField::new(256);
        let ks = ks_arg.clone().unwrap_or(vec![5, 10, 20, 40]);
        report(
            "mpfr256",
            &measure(&m, &base, &ks, &ZeroTest::rounding(&m, 64.0)),
            json,
        );
    }
    if run("mpfr53") {
        let m = MpfrField::new(53);
        let ks = ks_arg.clone().unwrap_or(vec![5, 10, 20, 40]);
        report(
            "mpfr53",
            &measure(&m, &base, &ks, &ZeroTest::rounding(&m, 64.0)),
            json,
        );
    }
    if run("q") {
        let ks = ks_arg.unwrap_or(vec![2, 4, 6, 8, 10]);
        report(
            "q",
            &measure(&RationalField, &base, &ks, &ZeroTest::EXACT),
            json,
        );
    }
}
