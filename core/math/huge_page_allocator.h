#pragma once
// Storage for the few arrays as long as a record (rates, phase: 20 MB for 7 h at 100 Hz) and the buffers that
// read it. Why: on the VMs we run on, the kernel's first touch of a fresh 4 kB page costs ~11 us, so a 20 MB
// array costs ~55 ms before any arithmetic is done; on 2 MB transparent huge pages it costs ~10 faults. Blocks
// of 512 kB and more are therefore rounded up to whole 2 MB pages, 2 MB-aligned and advised MADV_HUGEPAGE (a
// hint, harmless where absent: one fault then zeroes 2 MB in ~0.1 ms where 128 small faults took ~1.4 ms),
// and elements are default-initialised so that resize() does not zero what the caller is about to overwrite
// (class types still run their constructors).
#include <cstddef>
#include <cstdlib>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace northseek {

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
#if defined(__linux__) && defined(MADV_HUGEPAGE)
            if (p)
                madvise(p, bytes, MADV_HUGEPAGE);
#endif
        } else {
            static_assert(alignof(T) <= alignof(std::max_align_t), "over-aligned types need aligned_alloc");
            p = std::malloc(bytes > 0 ? bytes : 1);
        }
        if (!p)
            throw std::bad_alloc();
        return static_cast<T*>(p);
    }
    void deallocate(T* p, std::size_t) noexcept {
        std::free(p);
    }

    template <class U> void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args> void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }

    template <class U> bool operator==(const HugePageAllocator<U>&) const noexcept {
        return true;
    }
    template <class U> bool operator!=(const HugePageAllocator<U>&) const noexcept {
        return false;
    }
};

// A std::vector on HugePageAllocator: resize(n) leaves doubles unset, resize(n, 0.0) zeroes them.
template <class T> using LargeVector = std::vector<T, HugePageAllocator<T>>;

} // namespace northseek
