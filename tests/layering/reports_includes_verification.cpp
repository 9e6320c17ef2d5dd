// Must not compile: the report needs the results schema, not the verification layer.
#include "verification/suite.hpp"

int layering_probe() {
  return 0;
}
