/* SPDX-License-Identifier: Apache-2.0
 *
 * libFuzzer harness: the Monte Carlo dispersion file parser (plant/mc/mc_spec.c, mc_spec_load;
 * format in docs/monte-carlo.md). Byte 0 (mod 4) picks the scenario the file disperses
 * (SCENARIOS: the ones the shipped campaigns and test fixtures disperse), read once; the rest
 * is the dispersion file, written per run to a memfd that mc_spec_load reads by its
 * /proc/self/fd path (the parser takes a path). Invariants: a refusal reports an error; an
 * accepted file's set: overrides are within MC_SETS_MAX and each has a key path.
 */
#define _GNU_SOURCE
#include <stdbool.h>
#include <sys/mman.h>
#include <unistd.h>

#include "fuzz_common.h"
#include "mc_spec.h"
#include "scenario_source.h"

static const char *const SCENARIOS[] = {
    EDL_SOURCE_DIR "/scenarios/mer_ballistic.yaml",
    EDL_SOURCE_DIR "/scenarios/msl_npc_precision_landing.yaml",
    EDL_SOURCE_DIR "/scenarios/venus_aerocapture.yaml",
    EDL_SOURCE_DIR "/scenarios/mars_aerocapture.yaml",
};
#define N_SCENARIOS (sizeof SCENARIOS / sizeof SCENARIOS[0])

static scenario_source_t sources[N_SCENARIOS];
static int memfd = -1;
static char memfd_path[64];

int LLVMFuzzerInitialize(int *argc, char ***argv);

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    char err[1024];
    for (size_t i = 0u; i < N_SCENARIOS; i++) {
        if (scenario_source_read(SCENARIOS[i], &sources[i], err, sizeof err) != 0) {
            fprintf(stderr, "fuzz_mc_spec: %s\n", err);
            abort();
        }
    }
    memfd = memfd_create("edl-fuzz-mc-spec", MFD_CLOEXEC);
    FUZZ_CHECK(memfd >= 0);
    snprintf(memfd_path, sizeof memfd_path, "/proc/self/fd/%d", memfd);
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1u || size > 256u * 1024u) {
        return 0;
    }
    FUZZ_CHECK(ftruncate(memfd, 0) == 0);
    size_t len = size - 1u;
    FUZZ_CHECK(len == 0u || pwrite(memfd, data + 1, len, 0) == (ssize_t)len);
    static mc_spec_t spec;
    static scenario_errors_t errs;
    if (mc_spec_load(memfd_path, &sources[data[0] % N_SCENARIOS], &spec, &errs) != 0) {
        FUZZ_CHECK(errs.n_errors > 0u && errs.text[0] != '\0');
        return 0;
    }
    FUZZ_CHECK(errs.n_errors == 0u);
    static scenario_override_t ov[MC_SETS_MAX];
    size_t n = mc_set_overrides(&spec, ov);
    FUZZ_CHECK(n <= MC_SETS_MAX);
    for (size_t i = 0u; i < n; i++) {
        FUZZ_CHECK(ov[i].path != NULL && ov[i].path[0] != '\0' && ov[i].text != NULL);
    }
    return 0;
}
