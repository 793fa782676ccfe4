//! The real-time path allocates nothing: a counting global allocator sees zero
//! allocations and deallocations over 10 000 steps of the full model, over the CAN codec's
//! encode path, and over a snapshot and restore into a preallocated buffer.
//!
//! The counter counts only on a thread that switched it on, so the test harness's other
//! threads (and the set-up of each test) do not disturb it.
// A global allocator is an `unsafe` trait; the impl only counts and forwards to `System`.
#![allow(unsafe_code)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use railslip::plant::Plant;
use railslip::scenario::Scenario;
use railslip_can::heapless::Vec as FrameVec;
use railslip_can::{FRAMES_PER_TICK, Format, Frame, POINT_FRAMES_PER_TICK, encode, encode_points};

struct Counting;

thread_local! {
    /// (counting on this thread, allocations, deallocations). `const`-initialised and
    /// without a destructor, so reaching it never allocates.
    static COUNTS: Cell<(bool, usize, usize)> = const { Cell::new((false, 0, 0)) };
}

fn count(alloc: usize, dealloc: usize) {
    // NOTE: `try_with`: during thread teardown the slot may be gone; such calls are not ours.
    let _ = COUNTS.try_with(|c| {
        let (on, a, d) = c.get();
        if on {
            c.set((on, a + alloc, d + dealloc));
        }
    });
}

// SAFETY: every method forwards to `System` with the caller's arguments unchanged.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count(1, 0);
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count(1, 0);
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count(1, 1);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        count(0, 1);
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// (allocations, deallocations) made by `f` on this thread.
fn allocations_in(f: impl FnOnce()) -> (usize, usize) {
    COUNTS.with(|c| c.set((true, 0, 0)));
    f();
    let (_, a, d) = COUNTS.with(|c| c.replace((false, 0, 0)));
    (a, d)
}

fn paper() -> Box<dyn Plant> {
    Scenario::resolve("paper-240m")
        .expect("scenario")
        .build()
        .expect("build")
}

/// The counter works: a `Vec` that grows and drops is seen.
#[test]
fn the_counter_sees_allocations() {
    let (a, d) = allocations_in(|| {
        let mut v = Vec::with_capacity(1);
        v.extend([1u8, 2, 3]);
        drop(std::hint::black_box(v));
    });
    assert_eq!((a, d), (2, 2), "alloc + realloc, realloc + dealloc");
}

#[test]
fn ten_thousand_steps_of_the_full_model_allocate_nothing() {
    let mut plant = paper();
    assert_eq!(plant.modes(), railslip::scenario::spec::SCENARIO_MODES);
    let counts = allocations_in(|| {
        for _ in 0..10_000 {
            plant.step().expect("step");
        }
    });
    assert_eq!(
        counts,
        (0, 0),
        "(allocations, deallocations) in 10 000 steps"
    );
    assert_eq!(plant.output().step, 10_000);
}

/// The plant's publish path: a step, then its eight contact frames and sixteen point frames
/// encoded into a fixed-capacity frame buffer that is cleared every tick.
#[test]
fn the_can_encode_path_allocates_nothing() {
    let mut plant = paper();
    let mut frames: FrameVec<Frame, { FRAMES_PER_TICK + POINT_FRAMES_PER_TICK }> = FrameVec::new();
    let mut sent = 0;
    let counts = allocations_in(|| {
        for tick in 0..2_000u32 {
            let out = plant.step().expect("step");
            frames.clear();
            let done = encode(out, (tick % 16) as u8, Format::Classic, &mut frames)
                .expect("room for a tick's frames");
            sent += done.frames;
            let done = encode_points(out, (tick % 16) as u8, Format::Classic, &mut frames)
                .expect("room for a tick's point frames");
            sent += done.frames;
        }
    });
    assert_eq!(
        counts,
        (0, 0),
        "(allocations, deallocations) in 2 000 ticks"
    );
    assert_eq!(sent, 48_000);
}

/// Snapshot into and restore from a buffer allocated beforehand.
#[test]
fn snapshot_and_restore_allocate_nothing() {
    let mut plant = paper();
    let mut buf = vec![0u8; plant.snapshot_len() + 64];
    let counts = allocations_in(|| {
        for _ in 0..20 {
            plant.step().expect("step");
            let n = plant.snapshot(&mut buf).expect("snapshot");
            plant.restore(&buf[..n]).expect("restore");
        }
    });
    assert_eq!(
        counts,
        (0, 0),
        "(allocations, deallocations) in 20 snapshots"
    );
}
