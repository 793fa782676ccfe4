//! Times a fuzz target outside AFL++ (with the same instrumentation and checks), to find
//! what its inputs spend their time on; valgrind cannot run these binaries.
//!
//! ```sh
//! cd fuzz/afl && cargo afl build --release --example time_inputs
//! target/release/examples/time_inputs snapshot ../corpus/snapshot/*           # each file
//! MUTATE=20 target/release/examples/time_inputs snapshot ../corpus/snapshot/* # mutants
//! ```
//!
//! Each file is run `REPS` times (default 20) after one run (so the time is that of an input
//! the target has met before); with `MUTATE=N`, N mutants of every file (a few random byte
//! flips, overwrites, insertions and cuts, a fixed seed) are run once each, which is nearer
//! to what a fuzzer feeds. The times are per input: wall, and CPU (from `/proc/self/stat`,
//! which other processes on the core do not inflate).

use std::time::Instant;

fn main() {
    let mut args = std::env::args().skip(1);
    let name = args.next().expect("usage: time_inputs TARGET FILE...");
    let run = railslip_fuzz::TARGETS
        .iter()
        .find(|(n, _)| *n == name)
        .unwrap_or_else(|| panic!("no target {name}"))
        .1;
    let files: Vec<(String, Vec<u8>)> = args
        .map(|f| {
            let bytes = std::fs::read(&f).unwrap_or_else(|e| panic!("{f}: {e}"));
            (f, bytes)
        })
        .collect();
    let t = Instant::now();
    railslip_fuzz::warm_up(&name);
    eprintln!("warm-up {:.3} s", t.elapsed().as_secs_f64());
    let (wall, cpu) = (Instant::now(), cpu_s());
    let count = if let Some(per) = env("MUTATE") {
        let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
        for _ in 0..per {
            for (_, bytes) in &files {
                run(&mutant(bytes, &mut rng));
            }
        }
        per * files.len()
    } else {
        let reps = env("REPS").unwrap_or(20);
        for (f, bytes) in &files {
            run(bytes);
            let t = Instant::now();
            for _ in 0..reps {
                run(bytes);
            }
            let us = t.elapsed().as_secs_f64() * 1e6 / reps as f64;
            println!("{us:10.1} us  {:6} B  {f}", bytes.len());
        }
        (reps + 1) * files.len()
    };
    let per = |s: f64| s * 1e6 / count.max(1) as f64;
    eprintln!(
        "{count} inputs: {:.1} us each (wall), {:.1} us (CPU)",
        per(wall.elapsed().as_secs_f64()),
        per(cpu_s() - cpu)
    );
}

fn env(name: &str) -> Option<usize> {
    std::env::var(name).ok().map(|v| v.parse().expect(name))
}

/// xorshift64.
struct Rng(u64);

impl Rng {
    fn below(&mut self, n: usize) -> usize {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 % n.max(1) as u64) as usize
    }
}

fn mutant(bytes: &[u8], rng: &mut Rng) -> Vec<u8> {
    let mut b = bytes.to_vec();
    for _ in 0..1 << rng.below(4) {
        if b.is_empty() {
            b.push(b'0');
        }
        let i = rng.below(b.len());
        match rng.below(5) {
            0 => b[i] ^= 1 << rng.below(8),
            1 => b[i] = rng.below(256) as u8,
            2 => b.insert(i, b"0123456789 =.\n#a"[rng.below(16)]),
            3 => {
                let end = (i + 1 + rng.below(8)).min(b.len());
                b.drain(i..end);
            }
            _ => b[i] = b[rng.below(b.len())],
        }
    }
    b
}

/// User and system CPU time of this process, s.
fn cpu_s() -> f64 {
    let stat = std::fs::read_to_string("/proc/self/stat").expect("/proc/self/stat");
    let after_name = &stat[stat.rfind(')').expect("stat") + 2..];
    let fields: Vec<&str> = after_name.split(' ').collect();
    let ticks = |i: usize| fields[i].parse::<f64>().expect("stat");
    // NOTE: utime and stime, fields 14 and 15 of proc(5), in ticks of 1/100 s.
    (ticks(11) + ticks(12)) / 100.0
}
