// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <exception>
#include <thread>

namespace callipack::subdivide {

/// Whether work worth a thread (issue 16: a long text's programmes, seeds and layouts) is split
/// over two: `worth` and a second hardware thread.
inline bool twoThreads(bool worth)
{
    return worth && std::thread::hardware_concurrency() > 1;
}

/// body(i, second) for i in [0, count): the even i on this thread (second = false), the odd on
/// another when `split` (second = true), else all on this one. The work of one i must not depend
/// on another's; the first exception is rethrown once both threads are done.
template<typename Body>
void alternateOverTwoThreads(int count, bool split, Body &&body)
{
    if (!split || count < 2) {
        for (int i = 0; i < count; ++i)
            body(i, false);
        return;
    }
    std::exception_ptr failure;
    std::thread other([&] {
        try {
            for (int i = 1; i < count; i += 2)
                body(i, true);
        } catch (...) {
            failure = std::current_exception();
        }
    });
    try {
        for (int i = 0; i < count; i += 2)
            body(i, false);
    } catch (...) {
        other.join();
        throw;
    }
    other.join();
    if (failure)
        std::rethrow_exception(failure);
}

} // namespace callipack::subdivide
