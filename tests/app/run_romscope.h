#pragma once
// Moved to tests/support/run_romscope.h (the shared test-support folder); kept so includes of the
// old path go on working.
#include "support/run_romscope.h"
