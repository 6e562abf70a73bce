// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <pybind11/pybind11.h>

namespace saccade {

// saliency_help, saliency_plan and SaliencyWorker: `saccade saliency` for python3 -m saccade.batch
// (python/saccade/batch.py), which runs it on a Dask cluster.
void bind_saliency_batch(pybind11::module_& m);

}  // namespace saccade
