// Must not compile: the results schema is below the signal module.
#include "signal/travel_times.hpp"

int layering_probe() {
  return 0;
}
