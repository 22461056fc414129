#pragma once

// Boost.Container's inline-storage vectors, included once for the whole project: GCC 12 reports
// a bogus -Wstringop-overread / -Wstringop-overflow inside their moves at -O3 (the copy is
// bounded by size()), and a diagnostic pragma only works around the first inclusion.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstringop-overread"
#pragma GCC diagnostic ignored "-Wstringop-overflow"
#endif
#include <boost/container/small_vector.hpp>
#include <boost/container/static_vector.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
