#include "sims/check.hpp"

#include <cmath>
#include <sstream>

namespace testbed {

Check at_most(std::string name, double value, double bound, std::string source,
              std::string detail) {
  return Check{std::move(name),  value, Check::Op::at_most, bound, 0.0, std::move(source),
               std::move(detail)};
}

Check within(std::string name, double value, double lo, double hi, std::string source,
             std::string detail) {
  return Check{std::move(name),  value, Check::Op::within, lo, hi, std::move(source),
               std::move(detail)};
}

bool Check::pass() const {
  if (!std::isfinite(value)) return false;
  switch (op) {
    case Op::at_most:
      return value <= bound;
    case Op::at_least:
      return value >= bound;
    case Op::within:
      return value >= bound && value <= bound_hi;
    case Op::exceeds:
      return value > bound;
  }
  return false;
}

std::string Check::bound_text() const {
  std::ostringstream s;
  switch (op) {
    case Op::at_most:
      s << "<= " << bound;
      break;
    case Op::at_least:
      s << ">= " << bound;
      break;
    case Op::within:
      s << "in [" << bound << ", " << bound_hi << "]";
      break;
    case Op::exceeds:
      s << "> " << bound;
      break;
  }
  return s.str();
}

Json to_json(const Check& c) {
  static constexpr const char* kOps[] = {"<=", ">=", "in", ">"};
  Json bound = c.op == Check::Op::within ? Json::array({c.bound, c.bound_hi}) : Json(c.bound);
  return Json{{"name", c.name},    {"value", c.value}, {"op", kOps[static_cast<int>(c.op)]},
              {"bound", bound},    {"pass", c.pass()}, {"source", c.source},
              {"detail", c.detail}};
}

}  // namespace testbed
