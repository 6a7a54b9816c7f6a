// Must NOT compile: the executive core knows no robot words.
#include "tasks/messages.h"
