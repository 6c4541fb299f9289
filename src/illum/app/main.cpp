// SPDX-License-Identifier: Apache-2.0
#include "illum/app/cli.h"

int main(int argc, char** argv) { return illum::app::run(argc, argv); }
