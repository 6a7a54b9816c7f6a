// Must NOT compile: the robot's path (session/, stack/, ...) never sees the benchmarks.
#include "exec/app/bench/bench_nav.h"
