// `grainwave keys [--out FILE]`: the case-file key reference (docs/case-keys.md), generated from
// the case reader itself (verification/key_reference.hpp).
#include <fmt/core.h>

#include <string>

#include "app/command.hpp"
#include "verification/key_reference.hpp"

namespace grainwave::cli {
namespace {

const Registration kKeys{
    "keys",
    "print the case-file key reference (every key of `grainwave run`'s case files, with units, "
    "bounds and defaults) as Markdown",
    generated_document(grainwave::verification::case_key_reference_markdown, "key reference",
                       [](const std::string& file) {
                         return fmt::format("keys: {} keys -> {}",
                                            grainwave::verification::case_key_reference().size(),
                                            file);
                       })};

}  // namespace
}  // namespace grainwave::cli
