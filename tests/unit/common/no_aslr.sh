#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# Runs "$@" without address-space randomisation where the kernel allows it (setarch -R), else
# as it is. ThreadSanitizer builds need this on kernels with a high mmap randomisation, where
# TSan stops with "unexpected memory mapping"; cmake/EdlTest.cmake runs every unit test of an
# EDL_SANITIZE_THREAD build through it.
if setarch "$(uname -m)" -R true 2>/dev/null; then
    exec setarch "$(uname -m)" -R "$@"
fi
exec "$@"
