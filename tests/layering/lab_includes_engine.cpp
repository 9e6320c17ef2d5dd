// Must compile (the control of dem_includes_lab.cpp): the lab is built on the engine's API.
#include "dem/engine/simulation.hpp"
#include "lab/genesis.hpp"

int layering_probe() {
  return grainwave::dem::kWallCount;
}
