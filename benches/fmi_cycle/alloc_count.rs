//! Counts heap allocations of the whole process, the FMU binaries included.
//!
//! A Rust `#[global_allocator]` in the bench would not see them: every FMU is a cdylib with its
//! own copy of std, whose allocator calls the C library's `malloc`. So the bench defines `malloc`,
//! `calloc` and `realloc` itself (the executable's definitions interpose those of libc for every
//! shared library, the dlopened FMUs included) and forwards them to glibc's `__libc_*` entry points.
//! `free` is interposed too, for the heap bytes in use (each block's `malloc_usable_size`):
//! an allocation per cycle shows as one `malloc`, an instance's memory as the bytes in use after
//! it was created minus before. `posix_memalign` (Rust's allocator for alignments above 16) is
//! forwarded to `__libc_memalign`; `memalign`, `aligned_alloc` and `valloc` are not interposed
//! (nothing in the bench or the FMUs calls them).

use std::ffi::c_void;
use std::sync::atomic::{AtomicUsize, Ordering};

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);
/// Usable bytes of the blocks allocated and not freed (wrapping: frees of blocks allocated
/// before the counter existed cannot happen, every block goes through it).
static LIVE_BYTES: AtomicUsize = AtomicUsize::new(0);

extern "C" {
    fn __libc_malloc(size: usize) -> *mut c_void;
    fn __libc_calloc(count: usize, size: usize) -> *mut c_void;
    fn __libc_realloc(ptr: *mut c_void, size: usize) -> *mut c_void;
    fn __libc_memalign(align: usize, size: usize) -> *mut c_void;
    fn __libc_free(ptr: *mut c_void);
    fn malloc_usable_size(ptr: *mut c_void) -> usize;
}

/// Heap bytes in use now (usable sizes of the live blocks).
pub fn live_bytes() -> usize {
    LIVE_BYTES.load(Ordering::Relaxed)
}

/// Counts a new block (NULL: none).
fn allocated(ptr: *mut c_void) -> *mut c_void {
    if !ptr.is_null() {
        // SAFETY: a block just returned by glibc's allocator.
        let size = unsafe { malloc_usable_size(ptr) };
        LIVE_BYTES.fetch_add(size, Ordering::Relaxed);
    }
    ptr
}

/// Uncounts a block about to be freed or reallocated (NULL: none).
fn released(ptr: *mut c_void) {
    if !ptr.is_null() {
        // SAFETY: a live block of glibc's allocator (the caller's contract of free/realloc).
        let size = unsafe { malloc_usable_size(ptr) };
        LIVE_BYTES.fetch_sub(size, Ordering::Relaxed);
    }
}

/// Allocations so far (malloc, calloc and realloc calls of the process).
pub fn allocations() -> usize {
    ALLOCATIONS.load(Ordering::Relaxed)
}

/// The C library's `malloc`, counted.
///
/// # Safety
/// As `malloc(3)`.
#[no_mangle]
pub unsafe extern "C" fn malloc(size: usize) -> *mut c_void {
    ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
    // SAFETY: glibc's own malloc, with the caller's arguments.
    allocated(unsafe { __libc_malloc(size) })
}

/// The C library's `calloc`, counted.
///
/// # Safety
/// As `calloc(3)`.
#[no_mangle]
pub unsafe extern "C" fn calloc(count: usize, size: usize) -> *mut c_void {
    ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
    // SAFETY: glibc's own calloc, with the caller's arguments.
    allocated(unsafe { __libc_calloc(count, size) })
}

/// The C library's `realloc`, counted.
///
/// # Safety
/// As `realloc(3)`.
#[no_mangle]
pub unsafe extern "C" fn realloc(ptr: *mut c_void, size: usize) -> *mut c_void {
    ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
    // The old block is uncounted first: a realloc that fails leaves it, counted again below.
    released(ptr);
    // SAFETY: glibc's own realloc, with the caller's arguments.
    let new = unsafe { __libc_realloc(ptr, size) };
    match new.is_null() {
        true if size > 0 => allocated(ptr),
        _ => allocated(new),
    }
}

/// The C library's `free`, the block's bytes uncounted.
///
/// # Safety
/// As `free(3)`.
#[no_mangle]
pub unsafe extern "C" fn free(ptr: *mut c_void) {
    released(ptr);
    // SAFETY: glibc's own free, with the caller's argument.
    unsafe { __libc_free(ptr) }
}

/// `posix_memalign(3)` through glibc's memalign, counted.
///
/// # Safety
/// As `posix_memalign(3)`.
#[no_mangle]
pub unsafe extern "C" fn posix_memalign(out: *mut *mut c_void, align: usize, size: usize) -> i32 {
    if !align.is_power_of_two() || !align.is_multiple_of(std::mem::size_of::<usize>()) {
        return libc::EINVAL;
    }
    ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
    // SAFETY: glibc's own memalign, with a valid alignment.
    let ptr = allocated(unsafe { __libc_memalign(align, size) });
    if ptr.is_null() {
        return libc::ENOMEM;
    }
    // SAFETY: `out` is the caller's valid pointer (posix_memalign's contract).
    unsafe { *out = ptr };
    0
}

/// Heap bytes that `body` leaves in use, divided by `count` (what `count` live objects made
/// by `body` take each).
pub fn bytes_left(count: usize, body: impl FnOnce()) -> f64 {
    let before = live_bytes();
    body();
    live_bytes().wrapping_sub(before) as isize as f64 / count as f64
}

/// Allocations per call of `body` over `count` calls.
pub fn per_call(count: usize, mut body: impl FnMut()) -> f64 {
    let before = allocations();
    for _ in 0..count {
        body();
    }
    (allocations() - before) as f64 / count as f64
}
