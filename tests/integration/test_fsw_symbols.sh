#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Embedded discipline of the FSW partition (docs/design.md §5), checked on the built code rather
# than by reading it: what an FSW target links (the partition edl_fsw, edl_fswlib, the table codec
# edl_idl_core, the portable executive edl_rt_core and the FSW side of the lockstep protocol
# edl_bus_core; not fsw/app) may import only libm functions and memcpy/memset/memcmp (plus the
# sanitizer runtime in sanitizer builds).
# Any malloc, stdio, POSIX or OS symbol fails the test.
# usage: test_fsw_symbols.sh LIB.a [LIB.a ...]
set -u
allowed='^(sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|sqrt|cbrt|hypot|exp|erfc|log|log10|pow|fabs|fmod|floor|ceil|round|fmin|fmax|copysign|sincos|memcpy|memset|memcmp|memmove|__asan_.*|__ubsan_.*|__sanitizer_.*|_GLOBAL_OFFSET_TABLE_)$'
defined=$(for lib in "$@"; do nm --defined-only --format=posix "$lib" | awk 'NF >= 2 && $1 !~ /:$/ {print $1}'; done | sort -u)
imported=$(for lib in "$@"; do nm -u --format=posix "$lib" | awk 'NF >= 2 && $1 !~ /:$/ {print $1}'; done | sort -u)
external=$(comm -23 <(echo "$imported") <(echo "$defined"))
passed=0
failed=0
for sym in $external; do
  if echo "$sym" | grep -Eq "$allowed"; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAIL: the FSW partition imports $sym (only libm and mem* are allowed)"
  fi
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
