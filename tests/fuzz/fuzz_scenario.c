/* SPDX-License-Identifier: Apache-2.0
 *
 * libFuzzer harness: the scenario loader, from YAML text to a validated scenario
 * (docs/design.md §8, docs/scenarios.md): scenario_load_source (plant/scenario/scenario_source.h,
 * the text-level entry point scenario_load uses) on the input, as if it were a file in
 * scenarios/ (relative data paths resolve as for a shipped scenario), then, for a scenario it
 * accepts, plant_setup (the models and the FSW table, checked as the FSW checks it).
 * Invariants: a refusal reports at least one error and says where; an accepted scenario either
 * sets up or is refused with a message, never a crash.
 */
#include <stdbool.h>

#include "fuzz_common.h"
#include "plant_setup.h"
#include "scenario_source.h"

#define FUZZ_SCENARIO_PATH EDL_SOURCE_DIR "/scenarios/fuzz-input.yaml"
_Static_assert(sizeof FUZZ_SCENARIO_PATH <= SCENARIO_PATH_MAX, "source tree path too long");

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 256u * 1024u) {
        return 0; /* the loader's own 1 MiB limit is scenario_source_read's; keep runs short */
    }
    scenario_source_t src;
    memset(&src, 0, sizeof src);
    memcpy(src.path, FUZZ_SCENARIO_PATH, sizeof FUZZ_SCENARIO_PATH);
    src.text = (unsigned char *)fuzz_strdup(data, size);
    src.len = size;
    static scenario_t scn;
    static scenario_errors_t errs;
    static plant_setup_t ps;
    memset(&errs, 0, sizeof errs);
    int rc = scenario_load_source(&src, NULL, 0u, &scn, &errs);
    if (rc != 0) {
        FUZZ_CHECK(errs.n_errors > 0u && errs.text[0] != '\0');
    } else {
        FUZZ_CHECK(errs.n_errors == 0u);
        char err[4096] = "";
        if (plant_setup(&ps, &scn, EDL_SOURCE_DIR "/data", err, sizeof err) != 0) {
            FUZZ_CHECK(err[0] != '\0');
        }
    }
    free(src.text);
    return 0;
}
