// The pieces every format of a derivation shares: labels, the description, the analytical rates.
#include "derivation_notation.hpp"

namespace kinelab {

using symbolic::Notation;

std::pair<std::string, std::string> axisLabels(const symbolic::Derivation& d, int j) {
  if (d.fk.description != DescriptionKind::DenavitHartenberg)
    return {"w" + std::to_string(j + 1), "r" + std::to_string(j + 1)};
  const std::string k = std::to_string(d.fk.convention == DhConvention::Standard ? j : j + 1);
  return {"z" + k, "p" + k};
}

std::string descriptionText(const symbolic::Derivation& d) {
  switch (d.fk.description) {
    case DescriptionKind::DenavitHartenberg:
      return std::string(dhConventionName(d.fk.convention)) + " D-H table" +
             (d.derived_table ? ", derived by common normals" : "");
    case DescriptionKind::ElementaryTransforms: {
      std::string factors;
      for (const ElementaryTransform& f : d.robot.ets()) factors += " " + f.text(d.robot.jointNames());
      return "elementary transforms" + factors + " (e1, e2, ... by position)";
    }
    case DescriptionKind::Screws: return "screws (the product of exponentials e^[S1]q1 ... M)";
  }
  return "";
}

std::string determinantRows(const symbolic::TaskDeterminant& det) {
  std::string rows;
  for (const int r : det.rows)
    rows += (rows.empty() ? "" : " ") + std::string(symbolic::kJacobianRowNames[static_cast<std::size_t>(r)]);
  return rows;
}

Polynomials shown(const symbolic::Transform& T) {
  Polynomials rows;
  for (const auto& row : T.m) {
    rows.emplace_back();
    for (const symbolic::Polynomial& p : row) rows.back().push_back(p.withAngleSums());
  }
  return rows;
}

Polynomials shown(const symbolic::SymbolicJacobian& J) {
  Polynomials rows(6);
  for (int r = 0; r < 6; ++r)
    for (std::size_t c = 0; c < J.columns.size(); ++c)
      rows[static_cast<std::size_t>(r)].push_back(J.entry(r, static_cast<int>(c)).withAngleSums());
  return rows;
}

Strings Writer::strings(const Polynomials& rows) const {
  Strings out;
  for (const auto& row : rows) {
    out.emplace_back();
    for (const symbolic::Polynomial& p : row) out.back().push_back(symbolic::text(p, names, notation));
  }
  return out;
}

Strings analyticalRates(const symbolic::SymbolicAnalyticalJacobian& A, Notation notation) {
  Strings rows(3);
  for (const auto& column : A.rates)
    for (std::size_t i = 0; i < 3; ++i) {
      const symbolic::Quotient& rate = column[i];
      const std::string num = symbolic::text(rate.numerator, A.names, notation);
      if (rate.numerator.isZero() || rate.denominator.isConstant())
        rows[i].push_back(num);
      else if (notation == Notation::Latex)
        rows[i].push_back("\\frac{" + num + "}{" + symbolic::text(rate.denominator, A.names, notation) + "}");
      else
        rows[i].push_back("(" + num + ")/" + symbolic::text(rate.denominator, A.names, notation));
    }
  return rows;
}

}  // namespace kinelab
