// A lower layer including a higher one: check_layers.py must reject this tree.
#include "cli/atomic_file.hpp"
