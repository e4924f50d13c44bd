#include "json_io.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace poinsot::tools {
namespace {

using nlohmann::json;
using solver::Error;
using solver::ErrorCode;

// JSON has no NaN or infinity, but harnesses send them anyway: Python's json module writes bare NaN and Infinity,
// and a literal like 1e999 overflows. Such lines are rewritten with the non-finite values as marker strings, which
// the field readers accept as numbers, so that validation answers non_finite instead of bad_request.
std::string mark_non_finite(std::string_view line) {
  std::string out;
  out.reserve(line.size() + 16);
  bool in_string = false;
  for (std::size_t i = 0; i < line.size();) {
    const char ch = line[i];
    if (in_string) {
      out += ch;
      if (ch == '\\' && i + 1 < line.size()) {
        out += line[i + 1];
        i += 2;
        continue;
      }
      in_string = ch != '"';
      ++i;
      continue;
    }
    if (ch == '"') {
      in_string = true;
      out += ch;
      ++i;
      continue;
    }
    const bool starts_token = ch == '-' || ch == 'N' || ch == 'I' || (ch >= '0' && ch <= '9');
    if (!starts_token) {
      out += ch;
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < line.size() &&
           (std::isalnum(static_cast<unsigned char>(line[j])) || line[j] == '.' || line[j] == '+' || line[j] == '-')) {
      ++j;
    }
    const std::string token(line.substr(i, j - i));
    if (token == "NaN" || token == "-NaN") {
      out += "\"NaN\"";
    } else if (token == "Infinity" || token == "-Infinity") {
      out += "\"" + token + "\"";
    } else {
      const double v = std::strtod(token.c_str(), nullptr);
      out += std::isinf(v) ? (v > 0 ? std::string("\"Infinity\"") : std::string("\"-Infinity\"")) : token;
    }
    i = j;
  }
  return out;
}

bool non_finite_marker(const json& v, double& out) {
  if (!v.is_string()) return false;
  const auto& s = v.get_ref<const std::string&>();
  if (s == "NaN") {
    out = std::numeric_limits<double>::quiet_NaN();
  } else if (s == "Infinity") {
    out = std::numeric_limits<double>::infinity();
  } else if (s == "-Infinity") {
    out = -std::numeric_limits<double>::infinity();
  } else {
    return false;
  }
  return true;
}

bool read_number(const json& v, double& out) {
  if (v.is_number()) {
    out = v.get<double>();
    return true;
  }
  return non_finite_marker(v, out);
}

template <std::size_t N>
bool read_array(const json& j, const char* key, std::array<double, N>& out, Error& err) {
  const auto it = j.find(key);
  if (it == j.end()) {
    err = Error(ErrorCode::bad_request, "missing field \"%s\"", key);
    return false;
  }
  if (!it->is_array() || it->size() != N) {
    err = Error(ErrorCode::bad_request, "field \"%s\" must be an array of %zu numbers", key, N);
    return false;
  }
  for (std::size_t i = 0; i < N; ++i) {
    if (!read_number((*it)[i], out[i])) {
      err = Error(ErrorCode::bad_request, "field \"%s\"[%zu] is not a number", key, i);
      return false;
    }
  }
  return true;
}

json vec_json(const solver::Vec3& v) {
  return json::array({v.x(), v.y(), v.z()});
}
json quat_json(const solver::Quat& q) {
  return json::array({q.w(), q.x(), q.y(), q.z()});
}

// ---- Vehicle, limits and minimum T (issue 11) ----------------------------------------------------------------

bool read_min_T(const json& j, SolveRequest& r, Error& err) {
  r.min_T = true;
  if (const auto it = j.find("T_max_s"); it != j.end()) {
    if (!read_number(*it, r.T_max_s)) {
      err = Error(ErrorCode::bad_request, "field \"T_max_s\" is not a number");
      return false;
    }
  }
  if (!j.contains("limits")) {
    err = Error(ErrorCode::bad_request, "\"T_s\": \"min\" needs \"limits\"");
    return false;
  }
  return true;
}

// "inertia_kg_m2": [I1, I2, I3] (principal moments in body axes) or [[3], [3], [3]] (the full tensor).
bool read_inertia(const json& v, solver::Mat3& I, Error& err) {
  if (v.is_array() && v.size() == 3 && !v[0].is_array()) {
    std::array<double, 3> m{};
    if (!read_array(json{{"inertia_kg_m2", v}}, "inertia_kg_m2", m, err)) return false;
    I = solver::Vec3{m[0], m[1], m[2]}.asDiagonal();
    return true;
  }
  if (v.is_array() && v.size() == 3) {
    for (int row = 0; row < 3; ++row) {
      std::array<double, 3> m{};
      if (!read_array(json{{"inertia_kg_m2", v[static_cast<std::size_t>(row)]}}, "inertia_kg_m2", m, err)) {
        err = Error(ErrorCode::bad_request, "field \"inertia_kg_m2\" row %d must be an array of 3 numbers", row);
        return false;
      }
      for (int col = 0; col < 3; ++col) I(row, col) = m[static_cast<std::size_t>(col)];
    }
    return true;
  }
  err = Error(ErrorCode::bad_request, "field \"inertia_kg_m2\" must be [I1,I2,I3] or a 3x3 array of arrays");
  return false;
}

bool read_limits(const json& v, solver::ActuatorLimits& l, Error& err) {
  if (!v.is_object()) {
    err = Error(ErrorCode::bad_request, "field \"limits\" must be an object");
    return false;
  }
  for (const auto& [key, value] : v.items()) {
    if (key == "torque_Nm") {
      double t = 0.0;
      if (read_number(value, t)) {
        l.torque_Nm = solver::Vec3::Constant(t);
      } else {
        std::array<double, 3> m{};
        if (!read_array(v, "torque_Nm", m, err)) {
          err = Error(ErrorCode::bad_request, "limits.torque_Nm must be a number or an array of 3 numbers");
          return false;
        }
        l.torque_Nm = {m[0], m[1], m[2]};
      }
    } else if (key == "rate_rad_s" || key == "accel_rad_s2") {
      double x = 0.0;
      if (!read_number(value, x)) {
        err = Error(ErrorCode::bad_request, "limits.%s is not a number", key.c_str());
        return false;
      }
      (key == "rate_rad_s" ? l.rate_rad_s : l.accel_rad_s2) = x;
    } else {
      err = Error(ErrorCode::bad_request, "unknown field \"limits.%.40s\" (torque_Nm, rate_rad_s, accel_rad_s2)",
                  key.c_str());
      return false;
    }
    const double given = key == "torque_Nm"    ? l.torque_Nm.minCoeff()
                         : key == "rate_rad_s" ? l.rate_rad_s
                                               : l.accel_rad_s2;
    if (std::isfinite(given) && !(given > 0.0)) {
      err = Error(ErrorCode::bad_request, "limits.%s must be > 0", key.c_str());
      return false;
    }
  }
  return true;
}

bool read_vehicle(const json& j, solver::ManeuverSpec& spec, Error& err) {
  if (const auto it = j.find("inertia_kg_m2"); it != j.end()) {
    solver::Mat3 I;
    if (!read_inertia(*it, I, err)) return false;
    spec.vehicle = solver::Vehicle{I};
  }
  if (const auto it = j.find("limits"); it != j.end()) {
    if (!read_limits(*it, spec.actuator_limits, err)) return false;
  }
  return true;
}

void add_vehicle_request_fields(json& j, const SolveRequest& r) {
  if (r.spec.vehicle) {
    const solver::Mat3& I = r.spec.vehicle->inertia_kg_m2;
    if (I.isDiagonal()) {
      j["inertia_kg_m2"] = json::array({I(0, 0), I(1, 1), I(2, 2)});
    } else {
      j["inertia_kg_m2"] =
          json::array({vec_json(I.row(0).transpose()), vec_json(I.row(1).transpose()), vec_json(I.row(2).transpose())});
    }
  }
  const solver::ActuatorLimits& l = r.spec.actuator_limits;
  if (l.any()) {
    json lj = json::object();
    if (l.torque_Nm.maxCoeff() > 0.0) lj["torque_Nm"] = vec_json(l.torque_Nm);
    if (l.rate_rad_s > 0.0) lj["rate_rad_s"] = l.rate_rad_s;
    if (l.accel_rad_s2 > 0.0) lj["accel_rad_s2"] = l.accel_rad_s2;
    j["limits"] = std::move(lj);
  }
  if (r.min_T) {
    j["T_s"] = "min";
    j["T_max_s"] = r.T_max_s;
  }
}

json torque_parameters_json(const solver::TorqueLaw& law) {
  json inertia = json::array();
  for (int row = 0; row < 3; ++row) inertia.push_back(vec_json(law.inertia.row(row).transpose()));
  return {{"M0_nd", vec_json(law.M0)},
          {"c_nd", vec_json(law.c)},
          {"inertia_nd", std::move(inertia)},
          {"inertia_scale_kg_m2", law.scale_kg_m2}};
}

}  // namespace

solver::Result<SolveRequest> parse_request(std::string_view line) {
  json j = json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) j = json::parse(mark_non_finite(line), nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return Error(ErrorCode::bad_request, "the line is not valid JSON");
  return request_from_json(j);
}

solver::Result<SolveRequest> request_from_json(const json& j) {
  if (!j.is_object()) return Error(ErrorCode::bad_request, "a request must be a JSON object");
  SolveRequest r;
  if (const auto it = j.find("id"); it != j.end()) r.id = *it;
  Error err;
  std::array<double, 4> q0{}, qT{};
  std::array<double, 3> w0{}, wT{};
  if (!read_array(j, "q0", q0, err) || !read_array(j, "w0_rad_s", w0, err) || !read_array(j, "qT", qT, err) ||
      !read_array(j, "wT_rad_s", wT, err)) {
    return err;
  }
  const auto T = j.find("T_s");
  if (T == j.end()) return Error(ErrorCode::bad_request, "missing field \"T_s\"");
  double T_s = 0.0;
  if (T->is_string() && T->get_ref<const std::string&>() == "min") {
    if (!read_min_T(j, r, err)) return err;
    T_s = r.T_max_s;
  } else if (!read_number(*T, T_s)) {
    return Error(ErrorCode::bad_request, "field \"T_s\" is not a number (or \"min\")");
  } else if (j.contains("T_max_s")) {
    return Error(ErrorCode::bad_request, "field \"T_max_s\" needs \"T_s\": \"min\"");
  }
  r.spec.q0 = solver::from_wxyz(q0);
  r.spec.qT = solver::from_wxyz(qT);
  r.spec.w0_rad_s = {w0[0], w0[1], w0[2]};
  r.spec.wT_rad_s = {wT[0], wT[1], wT[2]};
  r.spec.T_s = T_s;
  if (!read_vehicle(j, r.spec, err)) return err;

  if (const auto m = j.find("method"); m != j.end()) {
    if (!m->is_string()) return Error(ErrorCode::unknown_method, "field \"method\" must be a string");
    const auto method = solver::method_from_string(m->get<std::string>());
    if (!method) {
      return Error(ErrorCode::unknown_method,
                   "unknown method \"%.40s\" (auto, eigenaxis, regular_precession, quasi_optimal, optimal)",
                   m->get<std::string>().c_str());
    }
    r.method = *method;
  }
  if (const auto s = j.find("sample_times_s"); s != j.end()) {
    if (!s->is_array()) return Error(ErrorCode::bad_request, "field \"sample_times_s\" must be an array");
    if (r.min_T) return Error(ErrorCode::bad_request, "sample_times_s needs a fixed T_s (not \"min\")");
    for (const auto& t : *s) {
      double ts = 0.0;
      if (!read_number(t, ts)) return Error(ErrorCode::bad_request, "sample_times_s holds a non-number");
      if (!std::isfinite(ts) || ts < 0.0 || (std::isfinite(r.spec.T_s) && ts > r.spec.T_s)) {
        return Error(ErrorCode::bad_sample_time, "sample time %g s is outside [0, T_s = %g s]", ts, r.spec.T_s);
      }
      r.sample_times_s.push_back(ts);
    }
  }
  return r;
}

json request_to_json(const SolveRequest& r) {
  json j{{"q0", quat_json(r.spec.q0)}, {"w0_rad_s", vec_json(r.spec.w0_rad_s)},
         {"qT", quat_json(r.spec.qT)}, {"wT_rad_s", vec_json(r.spec.wT_rad_s)},
         {"T_s", r.spec.T_s},          {"method", std::string(solver::to_string(r.method))}};
  if (!r.sample_times_s.empty()) j["sample_times_s"] = r.sample_times_s;
  if (r.id) j["id"] = *r.id;
  add_vehicle_request_fields(j, r);
  return j;
}

json error_to_json(const Error& e) {
  return {{"status", solver::is_rejection(e.code()) ? "rejected" : "failed"},
          {"error", {{"code", std::string(solver::to_string(e.code()))}, {"message", std::string(e.message())}}}};
}

void add_report_to_json(json& answer, const solver::SolveReport& report, solver::Method requested) {
  if (report.warning_count > 0) {
    json warnings = json::array();
    for (int i = 0; i < report.warning_count; ++i) warnings.push_back(std::string(report.warning(i)));
    answer["warnings"] = std::move(warnings);
  }
  if (requested != solver::Method::auto_select) return;
  json candidates = json::array();
  for (int i = 0; i < report.candidate_count; ++i) {
    const solver::SolveCandidate& c = report.candidates[static_cast<std::size_t>(i)];
    json entry{{"method", std::string(solver::to_string(c.method))}};
    if (c.ok) {
      entry["status"] = "ok";
      entry["J_nd"] = c.J_nd;
    } else {
      entry["status"] = solver::is_rejection(c.code) ? "rejected" : "failed";
      entry["code"] = std::string(solver::to_string(c.code));
    }
    candidates.push_back(std::move(entry));
  }
  answer["candidates"] = std::move(candidates);
}

json parameters_to_json(const solver::Profile& p) {
  if (const auto* law = std::get_if<solver::ConicalLaw>(&p.law())) {
    return {{"alpha1", law->alpha1}, {"alpha2", law->alpha2}, {"c", law->c}};
  }
  if (const auto* law = std::get_if<solver::TorqueLaw>(&p.law())) return torque_parameters_json(*law);
  const auto& law = std::get<solver::ExtremalLaw>(p.law());
  return {{"eps0_nd", vec_json(law.eps0)}, {"c_nd", vec_json(law.c)}};
}

json profile_to_json(const solver::VerifiedProfile& p, const std::vector<double>& sample_times_s) {
  json j{{"status", "ok"},
         {"method", std::string(solver::to_string(p.method()))},
         {"T_s", p.T_s()},
         {"J", p.J()},
         {"J_nd", p.J_nd()},
         {"parameters", parameters_to_json(p)},
         {"bc_residual", p.bc_residual()},
         {"peak_eps_rad_s2", p.peak_eps_rad_s2()},
         {"peak_w_rad_s", p.peak_w_rad_s()},
         {"eps_sq_bound_rad2_s4", p.eps_sq_bound_rad2_s4()}};
  if (!sample_times_s.empty()) {
    json samples = json::array();
    for (double t : sample_times_s) {
      const solver::KinematicState s = p.at(t);
      samples.push_back(
          {{"t_s", t}, {"q", quat_json(s.q)}, {"w_rad_s", vec_json(s.w)}, {"eps_rad_s2", vec_json(s.eps)}});
    }
    j["samples"] = std::move(samples);
  }
  return j;
}

void add_vehicle_fields(json& answer, const solver::Profile& p, const solver::Vehicle& vehicle) {
  const solver::TorqueSummary t = solver::torque_summary(p, vehicle);
  answer["J_torque"] = t.J_torque;
  answer["peak_torque_Nm"] = vec_json(t.peak_axis_Nm);
  answer["peak_torque_norm_Nm"] = t.peak_norm_Nm;
  if (const auto it = answer.find("samples"); it != answer.end()) {
    for (auto& sample : *it) {
      const solver::KinematicState s = p.at(sample["t_s"].get<double>());
      sample["torque_Nm"] = vec_json(solver::feedforward_torque(vehicle.inertia_kg_m2, s.w, s.eps));
    }
  }
}

}  // namespace poinsot::tools
