// Must NOT compile: tasks see HAL interfaces, never a backend.
#include "hal/sim/sim_kobuki.h"
