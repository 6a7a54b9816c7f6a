// Must NOT compile: the executive core knows nothing of the ROS-bag logs (exec/log/).
#include "exec/log/recorder.h"
