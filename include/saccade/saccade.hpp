// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The public API of saccade: include this one header.
#include "saccade/attend.hpp"
#include "saccade/backend.hpp"
#include "saccade/config.hpp"
#include "saccade/devices.hpp"
#include "saccade/error.hpp"
#include "saccade/fixation_metrics.hpp"
#include "saccade/fovea.hpp"
#include "saccade/fovea_pipeline.hpp"
#include "saccade/maps.hpp"
#include "saccade/pipeline.hpp"
#include "saccade/postprocess.hpp"
#include "saccade/version.hpp"
