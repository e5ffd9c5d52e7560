#pragma once
// The solver's parallel loops over an index range, on TBB, each with its body compiled once. TBB's partitioner runs
// a block of the range from several places; where the body is inlined at each, GCC may compile each copy its own
// way (other multiply-adds contracted into FMAs, a function inlined in one and called in another), and which copy
// takes which index follows the block sizes, so the thread count and the cores the process may use. Called through
// one function, an index gets the same bits on any thread or process count (DESIGN.md section 8).
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <cstddef>
#include <utility>

namespace sluice {

namespace detail {
template <class Body> [[gnu::noinline]] void runBlock(const Body& body, std::size_t begin, std::size_t end) {
    body(begin, end);
}
template <class T, class Body>
[[gnu::noinline]] T reduceBlock(const Body& body, std::size_t begin, std::size_t end, T acc) {
    for (std::size_t i = begin; i != end; ++i) acc = body(i, std::move(acc));
    return acc;
}
} // namespace detail

// body(begin, end) over blocks of [0, n) in parallel, each at least `grain` long (but the last): for a body that
// keeps something per block, such as a thread's scratch.
template <class Body> void parallelForBlocks(std::size_t n, std::size_t grain, const Body& body) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                      [&](const tbb::blocked_range<std::size_t>& r) { detail::runBlock(body, r.begin(), r.end()); });
}

// body(i) for every i in [0, n), in parallel.
template <class Body> void parallelFor(std::size_t n, const Body& body) {
    parallelForBlocks(n, 1, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i != end; ++i) body(i);
    });
}

// acc = body(i, acc) over [0, n) in parallel from `identity`, the blocks' results combined by join(a, b), which
// must not depend on how the range was split (a maximum, a minimum, a count) for the result to be the same on any
// thread count.
template <class T, class Body, class Join>
T parallelReduce(std::size_t n, T identity, const Body& body, const Join& join) {
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, n), identity,
        [&](const tbb::blocked_range<std::size_t>& r, T acc) {
            return detail::reduceBlock(body, r.begin(), r.end(), std::move(acc));
        },
        join);
}

} // namespace sluice
