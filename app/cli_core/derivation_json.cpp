// A derivation as JSON: every entry a string SymPy's sympify reads, matrices as arrays of rows.
#include "derivation_writer.hpp"

namespace kinelab {
namespace {

using symbolic::Notation;

Json stringMatrix(const std::vector<std::vector<std::string>>& rows) {
  Json out = Json::array();
  for (const auto& row : rows) out.push_back(row);
  return out;
}

/// ZYZ and RPY; `J` is the geometric Jacobian's text, whose linear rows both share.
Json analyticalJson(const symbolic::Derivation& d, const Strings& J) {
  Json out{{"zyz", nullptr}, {"rpy", nullptr}, {"angles", Json::object()}, {"singular", ""}};
  std::string singular;
  for (const auto* A : {&*d.zyz, &*d.rpy}) {
    const char* key = A->convention == EulerConvention::Zyz ? "zyz" : "rpy";
    const auto angles = symbolic::eulerAngleNames(A->convention);
    out["angles"][key] = {angles[0], angles[1], angles[2]};
    singular += (singular.empty() ? "" : "; ") + std::string(key) + ": " + A->singular;
    if (A->undefined_everywhere) continue;
    Strings rows(J.begin(), J.begin() + 3);
    for (auto& row : analyticalRates(*A, Notation::Python)) rows.push_back(std::move(row));
    out[key] = stringMatrix(rows);
  }
  out["singular"] = singular;
  return out;
}

/// One object per branch, {"branch", "steps", "q"}; null without a closed form. "steps" lists
/// [name, value] in evaluation order (the branch's signs, then every stage's definitions, the
/// joints among them), so that evaluating them in turn from the targets gives q.
Json ikJson(const symbolic::IkFormulas& ik) {
  if (ik.solver.empty()) return nullptr;
  Json out = Json::array();
  for (const symbolic::IkBranchFormulas& b : ik.branches) {
    Json steps = Json::array(), q = Json::array();
    for (const symbolic::IkDefinition& d : b.signs) steps.push_back({d.name, d.value.python});
    for (const symbolic::IkStage& stage : ik.stages)
      for (const symbolic::IkDefinition& d : stage.definitions) steps.push_back({d.name, d.value.python});
    for (const symbolic::Formula& f : b.q) q.push_back(f.python);
    out.push_back({{"branch", b.name}, {"steps", steps}, {"q", q}});
  }
  return out;
}

}  // namespace

Json derivationJson(const DerivationParts& parts, const symbolic::Derivation& d) {
  Writer w{d.fk.names, Notation::Python};
  const bool dh = d.fk.description == DescriptionKind::DenavitHartenberg;
  Json out{{"robot", d.robot.name()},
           {"description", descriptionKindName(d.fk.description)},
           {"convention", dh ? Json(dhConventionName(d.fk.convention)) : Json(nullptr)},
           {"derived_table", d.derived_table},
           {"choices", d.table_choices},
           {"variables", d.fk.names.joints}};
  Json parameters = Json::object();
  for (std::size_t k = 0; k < d.fk.names.parameters.size(); ++k)
    parameters[d.fk.names.parameters[k]] = d.fk.parameter_values[k];
  out["parameters"] = parameters;
  out["T"] = stringMatrix(w.transform(d.fk.tool));
  if (parts.frames) {
    out["frames"] = Json::array();
    for (std::size_t j = 0; j < d.fk.joint.size(); ++j)
      out["frames"].push_back(
          {{"A", stringMatrix(w.transform(d.fk.joint[j]))}, {"T", stringMatrix(w.transform(d.fk.cumulative[j]))}});
  }
  // written once: the analytical Jacobians share its linear rows
  const Strings J = parts.jacobian || parts.analytical ? w.jacobian(d.jacobian) : Strings{};
  if (parts.jacobian) {
    out["jacobian"] = stringMatrix(J);
    Json det{{"rows", Json::array()},
             {"value", nullptr},
             {"singular", symbolic::singularSetText(d.determinant, d.fk.names)}};
    for (const int row : d.determinant.rows)
      det["rows"].push_back(symbolic::kJacobianRowNames[static_cast<std::size_t>(row)]);
    if (!d.determinant.rows.empty()) det["value"] = w(d.determinant.value);
    out["determinant"] = det;
  }
  if (parts.analytical) out["analytical"] = analyticalJson(d, J);
  if (parts.ik) {
    out["ik"] = ikJson(*d.ik);
    Json targets = Json::array();
    for (const symbolic::Formula& t : d.ik->targets) targets.push_back(t.python);
    out["ik_targets"] = targets;
    out["ik_solver"] = d.ik->solver;
    out["ik_q_in_targets"] = d.ik->q_in_targets;
    if (d.ik->solver.empty()) out["ik_none"] = d.ik->why_none;
  }
  return out;
}

}  // namespace kinelab
