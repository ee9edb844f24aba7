// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The runs of a study are trained by experiments/Study.h.
#include "experiments/Study.h"
