// A derivation as LaTeX: the steps' amsmath fragments for KaTeX and Jupyter, or a whole document.
#include "derivation_steps.hpp"
#include "derivation_writer.hpp"

namespace kinelab {

void printDerivationLatex(std::ostream& out, const DerivationParts& parts, const symbolic::Derivation& d,
                          bool standalone) {
  std::vector<std::string> fragments;
  for (const DerivationStep& step : derivationSteps(parts, d))
    if (step.kind != StepKind::ReportNote) fragments.push_back(step.latex);  // the report's printouts are the panel's
  if (standalone) out << "\\documentclass{article}\n\\usepackage{amsmath}\n\\begin{document}\n\\small\n";
  for (std::size_t f = 0; f < fragments.size(); ++f)
    out << (f ? "\n" : "") << (standalone ? "\\[\n" + fragments[f] + "\n\\]\n" : fragments[f] + "\n");
  if (standalone) out << "\\end{document}\n";
}

}  // namespace kinelab
