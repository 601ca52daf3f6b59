#pragma once
// Storage for the few arrays as long as a record (rates, phase: 20 MB for 7 h at 100 Hz) and the buffers that
// read it. Why: on the VMs we run on, the kernel's first touch of a fresh 4 kB page costs ~11 us, so a 20 MB
// array costs ~55 ms before any arithmetic is done; on 2 MB transparent huge pages it costs ~10 faults.
// Blocks of 512 kB and more are therefore rounded up to whole 2 MB pages, 2 MB-aligned and advised
// MADV_HUGEPAGE (a hint, harmless where absent: one fault then zeroes 2 MB in ~0.1 ms where 128 small faults
// took ~1.4 ms), and elements are default-initialised so that resize() does not zero what the caller is about
// to overwrite (class types still run their constructors).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace northseek {

// Asks for transparent huge pages on the whole 4 kB pages of [p, p + bytes) (a hint; nothing where absent,
// and nothing below 2 MB). Also for arrays the allocator below does not own, such as a std::vector: only the
// 2 MB- aligned stretches inside them can become huge pages, which is why HugePageAllocator aligns its own
// blocks.
inline void adviseHugePages(void* p, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t page = 4096;
    if (bytes < (std::size_t(2) << 20))
        return;
    const std::uintptr_t b = reinterpret_cast<std::uintptr_t>(p) & ~(page - 1);
    const std::uintptr_t e = (reinterpret_cast<std::uintptr_t>(p) + bytes + page - 1) & ~(page - 1);
    if (e > b)
        madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
#else
    (void)p;
    (void)bytes;
#endif
}

template <class T> struct HugePageAllocator {
    using value_type = T;
    static constexpr std::size_t hugePage = std::size_t(2) << 20;
    static constexpr std::size_t hugeFrom = std::size_t(512) << 10;

    HugePageAllocator() noexcept = default;
    template <class U> HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

    T* allocate(std::size_t n) {
        if (n > static_cast<std::size_t>(-1) / sizeof(T))
            throw std::bad_array_new_length();
        std::size_t bytes = n * sizeof(T);
        void* p = nullptr;
        if (bytes >= hugeFrom) {
            bytes = (bytes + hugePage - 1) / hugePage * hugePage;
            p = std::aligned_alloc(hugePage, bytes);
            if (p)
                adviseHugePages(p, bytes);
        } else {
            static_assert(alignof(T) <= alignof(std::max_align_t), "over-aligned types need aligned_alloc");
            p = std::malloc(bytes > 0 ? bytes : 1);
        }
        if (!p)
            throw std::bad_alloc();
        return static_cast<T*>(p);
    }
    void deallocate(T* p, std::size_t) noexcept { std::free(p); }

    template <class U> void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args> void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }

    template <class U> bool operator==(const HugePageAllocator<U>&) const noexcept { return true; }
    template <class U> bool operator!=(const HugePageAllocator<U>&) const noexcept { return false; }
};

// A std::vector on HugePageAllocator: resize(n) leaves doubles unset, resize(n, 0.0) zeroes them.
template <class T> using LargeVector = std::vector<T, HugePageAllocator<T>>;

} // namespace northseek
