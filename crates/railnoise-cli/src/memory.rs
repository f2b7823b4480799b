//! How the process's allocator keeps the memory a sweep frees.

/// Size of the reservation that sets the allocator's thresholds [bytes]: at most glibc's
/// largest dynamic mmap threshold (32 MiB on 64-bit targets), less room for its header.
const RESERVATION: usize = 16 << 20;

/// Reserves and frees a block of 16 MiB (`RESERVATION`), never touched, so that later blocks of
/// up to that size are reused rather than returned to the system and faulted in afresh.
///
/// A sweep's points each allocate their line spectra (some 10⁴ lines of 16 bytes a spectrum at
/// low speed) and free them. glibc maps blocks above its mmap threshold (128 KiB at start)
/// afresh, and trims the heap's top above twice that, so each point's first writes to them
/// were page faults (3.1 µs each here). Freeing a mapped block raises both thresholds to its
/// size (mallopt(3), "M_MMAP_THRESHOLD"): after this, the 80-point Fig. 13 sweep takes about
/// 1 950 page faults instead of 3 030, the 240-point one 4 120 instead of 7 240. With another
/// allocator it costs a reservation and its release.
pub fn keep_freed_memory() {
    drop(std::hint::black_box(Vec::<u8>::with_capacity(RESERVATION)));
}
