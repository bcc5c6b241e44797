/* SPDX-License-Identifier: Apache-2.0
 *
 * Anchor of the edl_idl library: the library's code is the idlc-generated edl.c (topic
 * descriptors of the edl.idl that idl/gen/edlgen.py generates); this file only gives CMake a source
 * of its own.
 */
#include "edl.h"
