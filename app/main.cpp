// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdio>
#include <cstring>
#include <string>

#include "Commands.h"

int main(int argc, char** argv) { return oceanrl::cli::dispatch(argc, argv); }
