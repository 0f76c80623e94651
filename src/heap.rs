//! The wasm build's allocator for batch buffers: a first-fit free list,
//! address-ordered so that freed neighbours merge again.
//!
//! Nothing else in rotkit allocates (errors are `Copy`, kernels work on the
//! stack), so the buffers JavaScript asks for through `rk_alloc` are the
//! whole heap: a few long-lived `Batch` buffers and one short-lived buffer
//! per `convert` call. For that, a list walk is as fast as any allocator,
//! and it is about 800 bytes of wasm where std's dlmalloc is 7 KB.
//!
//! Memory comes from `grow(pages)` (wasm's `memory.grow`), which returns
//! the byte address of new pages or `None`. Blocks are 8-aligned, with an
//! 8-byte header holding their size; a free block also holds the address
//! of the next free one.

/// Bytes per wasm page.
pub(crate) const PAGE: usize = 65536;
/// Header bytes before each block's payload (its size).
const HEADER: usize = 8;
/// The smallest block: a header and a next-free address.
const MIN_BLOCK: usize = 16;

pub(crate) struct Heap<G: FnMut(usize) -> Option<usize>> {
    /// Address of the first free block, 0 for none.
    free: usize,
    grow: G,
}

impl<G: FnMut(usize) -> Option<usize>> Heap<G> {
    pub(crate) const fn new(grow: G) -> Self {
        Heap { free: 0, grow }
    }

    /// A zeroed, 8-aligned buffer of `bytes` bytes, or `None` when memory
    /// cannot grow enough.
    ///
    /// # Safety
    /// Addresses handed out by `grow` must be writable memory owned by
    /// this heap.
    pub(crate) unsafe fn alloc(&mut self, bytes: usize) -> Option<usize> {
        let need = bytes.checked_add(HEADER + 7)? / 8 * 8;
        let need = need.max(MIN_BLOCK);
        loop {
            let (mut prev, mut at) = (0, self.free);
            while at != 0 {
                // SAFETY: `at` is a free block of this heap.
                let (size, next) = unsafe { (read(at), read(at + 8)) };
                if size >= need {
                    let rest = size - need;
                    let replacement = if rest >= MIN_BLOCK {
                        // SAFETY: the tail of the block is this heap's.
                        unsafe {
                            write(at + need, rest);
                            write(at + need + 8, next);
                        }
                        at + need
                    } else {
                        next
                    };
                    let used = if rest >= MIN_BLOCK { need } else { size };
                    // SAFETY: as above; `prev` is 0 or a free block.
                    unsafe {
                        self.link(prev, replacement);
                        write(at, used);
                        std::ptr::write_bytes((at + HEADER) as *mut u8, 0, used - HEADER);
                    }
                    return Some(at + HEADER);
                }
                (prev, at) = (at, next);
            }
            // Nothing fits: grow by at least 1 MiB, to keep growth rare.
            let pages = need.div_ceil(PAGE).max(16);
            let start = (self.grow)(pages)?;
            // SAFETY: the new pages are this heap's.
            unsafe {
                write(start, pages * PAGE);
                self.release(start);
            }
        }
    }

    /// Returns the buffer at `ptr` (from [`Heap::alloc`]) to the free list,
    /// merging it with free neighbours.
    ///
    /// # Safety
    /// `ptr` must come from this heap's `alloc` and not be freed yet.
    pub(crate) unsafe fn free(&mut self, ptr: usize) {
        // SAFETY: the caller's contract.
        unsafe { self.release(ptr - HEADER) }
    }

    /// Inserts the block at `block` (its size in its header) in address
    /// order, merging it with the free blocks it touches.
    unsafe fn release(&mut self, block: usize) {
        let (mut prev, mut next) = (0, self.free);
        while next != 0 && next < block {
            // SAFETY: `next` is a free block.
            (prev, next) = (next, unsafe { read(next + 8) });
        }
        // SAFETY: every address here is a block of this heap.
        unsafe {
            let mut size = read(block);
            if next != 0 && block + size == next {
                size += read(next);
                next = read(next + 8);
            }
            write(block, size);
            write(block + 8, next);
            if prev != 0 && prev + read(prev) == block {
                write(prev, read(prev) + size);
                write(prev + 8, next);
            } else {
                self.link(prev, block);
            }
        }
    }

    /// Makes `block` follow `prev` (or head the list when `prev` is 0).
    unsafe fn link(&mut self, prev: usize, block: usize) {
        if prev == 0 {
            self.free = block;
        } else {
            // SAFETY: `prev` is a free block.
            unsafe { write(prev + 8, block) }
        }
    }

    /// The free blocks as (address, size), in order: for tests.
    #[cfg(test)]
    fn free_blocks(&self) -> Vec<(usize, usize)> {
        let mut out = Vec::new();
        let mut at = self.free;
        while at != 0 {
            // SAFETY: `at` is a free block.
            unsafe {
                out.push((at, read(at)));
                at = read(at + 8);
            }
        }
        out
    }
}

unsafe fn read(at: usize) -> usize {
    // SAFETY: the callers pass 8-aligned addresses of this heap.
    unsafe { *(at as *const u64) as usize }
}

unsafe fn write(at: usize, value: usize) {
    // SAFETY: as for `read`.
    unsafe { *(at as *mut u64) = value as u64 }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A heap over a Vec that grows page by page, up to `pages` pages.
    fn arena(pages: usize) -> (Vec<u64>, usize) {
        let memory = vec![0u64; pages * PAGE / 8];
        let base = memory.as_ptr() as usize;
        (memory, base)
    }

    #[test]
    fn buffers_are_disjoint_zeroed_and_merge_back_when_freed() {
        let (_memory, base) = arena(64);
        let mut used = 0;
        let mut heap = Heap::new(move |pages: usize| {
            (used + pages <= 64).then(|| {
                used += pages;
                base + (used - pages) * PAGE
            })
        });
        let mut rng = 0x9e37_79b9_7f4a_7c15u64;
        let mut live: Vec<(usize, usize, u8)> = Vec::new();
        for step in 0..20_000u32 {
            rng ^= rng << 13;
            rng ^= rng >> 7;
            rng ^= rng << 17;
            if live.len() < 40 && rng % 3 != 0 {
                let bytes = [0, 1, 7, 8, 9, 24, 100, 4096, 70_000][(rng >> 8) as usize % 9];
                // SAFETY: the arena's pages are this heap's.
                let p = unsafe { heap.alloc(bytes) }.expect("memory");
                assert_eq!(p % 8, 0);
                // SAFETY: p has `bytes` bytes.
                let buf = unsafe { std::slice::from_raw_parts_mut(p as *mut u8, bytes) };
                assert!(buf.iter().all(|b| *b == 0), "zeroed");
                buf.fill(step as u8);
                for &(q, n, _) in &live {
                    assert!(p + bytes <= q || q + n <= p, "overlap");
                }
                live.push((p, bytes, step as u8));
            } else if !live.is_empty() {
                let (p, n, mark) = live.swap_remove((rng >> 16) as usize % live.len());
                // SAFETY: p has n bytes, still allocated.
                let buf = unsafe { std::slice::from_raw_parts(p as *const u8, n) };
                assert!(buf.iter().all(|b| *b == mark), "contents kept");
                // SAFETY: from this heap, freed once.
                unsafe { heap.free(p) };
            }
        }
        for (p, _, _) in live {
            // SAFETY: as above.
            unsafe { heap.free(p) };
        }
        // Everything merged back: one free block per contiguous run of pages.
        let blocks = heap.free_blocks();
        assert_eq!(blocks.len(), 1, "{blocks:?}");
        assert_eq!(blocks[0].0, base);
        assert_eq!(blocks[0].1 % PAGE, 0);
    }

    #[test]
    fn exhausted_memory_is_none() {
        let (_memory, base) = arena(16);
        let mut given = false;
        let mut heap = Heap::new(move |pages: usize| {
            (!given && pages <= 16).then(|| {
                given = true;
                base
            })
        });
        // SAFETY: the arena's pages are this heap's.
        unsafe {
            assert!(heap.alloc(17 * PAGE).is_none());
            let a = heap.alloc(PAGE).unwrap();
            assert!(heap.alloc(16 * PAGE).is_none());
            heap.free(a);
            assert!(heap.alloc(usize::MAX).is_none());
            assert!(heap.alloc(15 * PAGE).is_some());
        }
    }
}
