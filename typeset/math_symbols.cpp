// The command table: Greek letters, function names, operators, punctuation and spaces, each shown
// with a glyph the panels' font atlas holds (render/scene/glyph_atlas.cpp lists them).
#include "math_symbols.hpp"

#include <array>

namespace kinelab::typeset {
namespace {

using K = NodeKind;

constexpr std::array kCommands = {
    MathCommand{"alpha", K::Symbol, "α"},
    MathCommand{"beta", K::Symbol, "β"},
    MathCommand{"gamma", K::Symbol, "γ"},
    MathCommand{"delta", K::Symbol, "δ"},
    MathCommand{"epsilon", K::Symbol, "ε"},
    MathCommand{"zeta", K::Symbol, "ζ"},
    MathCommand{"eta", K::Symbol, "η"},
    MathCommand{"theta", K::Symbol, "θ"},
    MathCommand{"kappa", K::Symbol, "κ"},
    MathCommand{"lambda", K::Symbol, "λ"},
    MathCommand{"mu", K::Symbol, "μ"},
    MathCommand{"nu", K::Symbol, "ν"},
    MathCommand{"xi", K::Symbol, "ξ"},
    MathCommand{"pi", K::Symbol, "π"},
    MathCommand{"rho", K::Symbol, "ρ"},
    MathCommand{"sigma", K::Symbol, "σ"},
    MathCommand{"tau", K::Symbol, "τ"},
    MathCommand{"phi", K::Symbol, "φ"},
    MathCommand{"varphi", K::Symbol, "φ"},
    MathCommand{"chi", K::Symbol, "χ"},
    MathCommand{"psi", K::Symbol, "ψ"},
    MathCommand{"omega", K::Symbol, "ω"},
    MathCommand{"Gamma", K::Symbol, "Γ"},
    MathCommand{"Delta", K::Symbol, "Δ"},
    MathCommand{"Theta", K::Symbol, "Θ"},
    MathCommand{"Lambda", K::Symbol, "Λ"},
    MathCommand{"Pi", K::Symbol, "Π"},
    MathCommand{"Sigma", K::Symbol, "Σ"},
    MathCommand{"Phi", K::Symbol, "Φ"},
    MathCommand{"Psi", K::Symbol, "Ψ"},
    MathCommand{"Omega", K::Symbol, "Ω"},
    MathCommand{"sin", K::Function, "sin"},
    MathCommand{"cos", K::Function, "cos"},
    MathCommand{"tan", K::Function, "tan"},
    MathCommand{"cot", K::Function, "cot"},
    MathCommand{"arcsin", K::Function, "arcsin"},
    MathCommand{"arccos", K::Function, "arccos"},
    MathCommand{"arctan", K::Function, "arctan"},
    MathCommand{"exp", K::Function, "exp"},
    MathCommand{"log", K::Function, "log"},
    MathCommand{"ln", K::Function, "ln"},
    MathCommand{"det", K::Function, "det"},
    MathCommand{"min", K::Function, "min"},
    MathCommand{"max", K::Function, "max"},
    MathCommand{"times", K::Operator, "×"},
    MathCommand{"cdot", K::Operator, "·"},
    MathCommand{"pm", K::Operator, "±"},
    MathCommand{"leq", K::Operator, "≤"},
    MathCommand{"le", K::Operator, "≤"},
    MathCommand{"geq", K::Operator, "≥"},
    MathCommand{"ge", K::Operator, "≥"},
    MathCommand{"to", K::Operator, "→"},
    MathCommand{"rightarrow", K::Operator, "→"},
    MathCommand{"ldots", K::Symbol, "…"},
    MathCommand{"dots", K::Symbol, "…"},
    MathCommand{",", K::Space, "", 3.0f / 18.0f},
    MathCommand{":", K::Space, "", 4.0f / 18.0f},
    MathCommand{";", K::Space, "", 5.0f / 18.0f},
    MathCommand{"!", K::Space, "", -3.0f / 18.0f},
    MathCommand{"quad", K::Space, "", 1.0f},
    MathCommand{"qquad", K::Space, "", 2.0f},
    MathCommand{" ", K::Space, "", 0.25f},
    MathCommand{"{", K::Open, "{"},
    MathCommand{"}", K::Close, "}"},
};

}  // namespace

std::optional<MathCommand> mathCommand(std::string_view name) {
  for (const MathCommand& c : kCommands)
    if (c.name == name) return c;
  return std::nullopt;
}

}  // namespace kinelab::typeset
