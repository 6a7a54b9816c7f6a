// Must compile: the positive control for the layering tests.
#include "algorithms/geometry/pose2d.h"
#include "exec/task.h"
#include "hal/base.h"
int main() { return 0; }
