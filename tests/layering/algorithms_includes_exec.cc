// Must NOT compile: algorithms may not see the executive.
#include "exec/executive.h"
