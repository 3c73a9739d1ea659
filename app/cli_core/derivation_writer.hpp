// The three formats of `kinelab derive`: text, LaTeX fragments (the panel's steps) and JSON for SymPy.
#pragma once

#include <ostream>

#include "derivation_notation.hpp"
#include "json_values.hpp"

namespace kinelab {

void printDerivationText(std::ostream& out, const DerivationParts& parts, const symbolic::Derivation& d);
/// Fragments separated by blank lines, or with `standalone` a whole amsmath document.
void printDerivationLatex(std::ostream& out, const DerivationParts& parts, const symbolic::Derivation& d,
                          bool standalone);
Json derivationJson(const DerivationParts& parts, const symbolic::Derivation& d);

}  // namespace kinelab
