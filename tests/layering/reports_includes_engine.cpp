// Must not compile: the report reads results folders and knows nothing of the engine.
#include "dem/engine/simulation.hpp"

int layering_probe() {
  return grainwave::dem::kWallCount;
}
