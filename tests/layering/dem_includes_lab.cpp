// Must not compile: the engine is below the lab built on it.
#include "lab/genesis.hpp"

int layering_probe() {
  return 0;
}
