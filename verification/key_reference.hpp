#pragma once
// The case-file key reference (docs/case-keys.md), generated from the case reader itself: a set
// of exemplar case files that between them take every branch of read_case is read with a
// KeyRecorder attached (verification/config.hpp), and every key the reader asked for is listed
// with its kind, units, bounds, default and the discriminator it depends on ("when path.type:
// general"). A key the reader learns is in the reference the moment an exemplar reaches it;
// tests/verification/test_key_reference.cpp fails when docs/case-keys.md is not the generated
// text, and when a shipped case file uses a key the exemplars do not reach.
#include <string>
#include <vector>

#include "verification/config.hpp"

namespace grainwave::verification {

struct KeyEntry {
  KeyUse use;
  std::string when;  // "" or e.g. "path.type: triaxial or uniaxial-strain"
};

// Every key of a case file, in the order the reader asks for them, one entry per distinct
// description of a key.
std::vector<KeyEntry> case_key_reference();

// The reference as a Markdown document (a table per top-level section).
std::string case_key_reference_markdown();

// The keys (generic paths, "path.segments[].x") a case file's text holds, for the coverage test.
std::vector<std::string> keys_in_case_text(const std::string& yaml_text, const std::string& name);

}  // namespace grainwave::verification
