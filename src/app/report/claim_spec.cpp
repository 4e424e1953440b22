#include "app/report/claim_spec.hpp"

#include <algorithm>
#include <cmath>

#include "app/report/claim_measures.hpp"
#include "app/report/report_kit.hpp"
#include "core/atomic_file.hpp"
#include "evolve/training/toml_fields.hpp"

namespace testbed::cli {

namespace {

using run::parse_toml_document;
using run::toml_fail;
using run::toml_reject_unknown;
using run::toml_text;

constexpr std::pair<const char*, Expect> kExpectNames[] = {
    {"greater", Expect::greater},     {"less", Expect::less},
    {"differs", Expect::differs},     {"narrower", Expect::narrower},
    {"equivalent", Expect::equivalent}, {"at-least", Expect::at_least},
    {"at-most", Expect::at_most},     {"estimate", Expect::estimate},
    {"describe", Expect::describe}};

std::string allowed_expects() {
  std::vector<std::string> names;
  for (const auto& [name, e] : kExpectNames) names.emplace_back(name);
  return joined(names);
}

// The keys a part may hold; a claim may hold them too (as its parts' defaults).
#define PART_KEYS \
  "measure", "a", "b", "b_measure", "value", "baseline", "against", "expect", "size", "published"

// One value, or a non-empty array of them, each checked by `one` (which throws the message).
template <typename T, typename Read>
std::vector<T> one_or_many(const toml::node& n, const std::string& source, const std::string& key,
                           Read one) {
  std::vector<T> out;
  if (const toml::array* a = n.as_array()) {
    for (const toml::node& x : *a) out.push_back(one(x));
    if (out.empty()) toml_fail(source, key, "must not be empty");
  } else {
    out.push_back(one(n));
  }
  return out;
}

// A number or an array of numbers.
std::vector<double> numbers(const toml::node& n, const std::string& source,
                            const std::string& key) {
  return one_or_many<double>(n, source, key, [&](const toml::node& x) {
    const std::optional<double> v = x.value<double>();
    if (!x.is_number() || !v || !std::isfinite(*v))
      toml_fail(source, key, "must be a finite number or an array of them");
    return *v;
  });
}

// A string or an array of strings.
std::vector<std::string> names(const toml::node& n, const std::string& source,
                               const std::string& key) {
  return one_or_many<std::string>(n, source, key, [&](const toml::node& x) {
    if (!x.is_string() || x.value<std::string>()->empty())
      toml_fail(source, key, "must be a name or an array of names");
    return *x.value<std::string>();
  });
}

std::vector<Published> published_intervals(const toml::node& n, const std::string& source,
                                           const std::string& key) {
  const toml::array* a = n.as_array();
  if (!a || a->empty())
    toml_fail(source, key, "must be an array of { name = \"...\", low = X, high = Y }");
  std::vector<Published> out;
  for (const toml::node& x : *a) {
    const toml::table* t = x.as_table();
    if (!t) toml_fail(source, key, "each entry must be { name = \"...\", low = X, high = Y }");
    toml_reject_unknown(*t, {"name", "low", "high"}, source, key + ".");
    Published p;
    p.name = toml_text(*t, "name", source, key + ".", true);
    const auto low = t->get("low") ? t->get("low")->value<double>() : std::nullopt;
    const auto high = t->get("high") ? t->get("high")->value<double>() : std::nullopt;
    if (!low || !high || !(*low <= *high))
      toml_fail(source, key, "each entry needs numbers low <= high");
    p.low = *low;
    p.high = *high;
    out.push_back(p);
  }
  return out;
}

void check_measure(const std::string& m, const std::string& source, const std::string& key) {
  if (m.empty() || find_measure(m)) return;
  toml_fail(source, key, "'" + m + "' is not a measure (allowed: " + joined(measure_names()) + ")");
}

// Reads the part's keys from `t` over the defaults `base` (the claim's own keys).
ClaimPart read_part(const toml::table& t, const ClaimPart& base, const std::string& source,
                    const std::string& where) {
  ClaimPart p = base;
  if (const auto s = toml_text(t, "measure", source, where, false); !s.empty()) p.measure = s;
  if (const auto s = toml_text(t, "a", source, where, false); !s.empty()) p.a = s;
  for (auto [key, field] : {std::pair{"b", &p.b}, std::pair{"b_measure", &p.b_measure},
                            std::pair{"against", &p.against}})
    if (const auto s = toml_text(t, key, source, where, false); !s.empty()) *field = s;
  if (t.get("value")) p.values = numbers(*t.get("value"), source, where + "value");
  if (t.get("baseline")) p.baselines = names(*t.get("baseline"), source, where + "baseline");
  if (const toml::node* v = t.get("size")) {
    const std::optional<double> x = v->value<double>();
    if (!v->is_number() || !x || !std::isfinite(*x))
      toml_fail(source, where + "size", "must be a finite number");
    p.size = x;
  }
  if (const toml::node* v = t.get("published"))
    p.published = published_intervals(*v, source, where + "published");
  if (t.get("expect")) {
    const std::string expect = toml_text(t, "expect", source, where, true);
    const auto* e = std::find_if(std::begin(kExpectNames), std::end(kExpectNames),
                                 [&](const auto& x) { return expect == x.first; });
    if (e == std::end(kExpectNames))
      toml_fail(source, where + "expect",
                "'" + expect + "' is not allowed (allowed: " + allowed_expects() + ")");
    p.expect = e->second;
  }
  return p;
}

// What a finished part must hold, as one message per mistake.
void check_part(const ClaimPart& p, const std::string& source, const std::string& where) {
  if (p.measure.empty()) toml_fail(source, where + "measure", "missing");
  if (p.a.empty()) toml_fail(source, where + "a", "missing");
  check_measure(p.measure, source, where + "measure");
  check_measure(p.b_measure, source, where + "b_measure");
  check_measure(p.against, source, where + "against");
  const MeasureInfo& m = *find_measure(p.measure);
  const ClaimKind kind = kind_of(p.expect);
  const int compared =
      !p.b.empty() + !p.values.empty() + !p.baselines.empty() + !p.against.empty();
  if (kind == ClaimKind::difference || kind == ClaimKind::equivalence) {
    if (compared != 1)
      toml_fail(source, where + "b", "give exactly one of b, value, baseline or against");
  } else if (compared > 1) {
    toml_fail(source, where + "b", "give at most one of b, value, baseline or against");
  }
  if (!p.b_measure.empty() && p.b.empty())
    toml_fail(source, where + "b_measure", "goes with 'b' only");
  if (p.expect == Expect::narrower && p.against.empty())
    toml_fail(source, where + "expect", "'narrower' goes with 'against'");
  if (!p.against.empty() && kind != ClaimKind::difference)
    toml_fail(source, where + "against", "goes with greater, less, differs or narrower");
  if (kind == ClaimKind::equivalence) {
    if (p.b.empty())
      toml_fail(source, where + "expect",
                "'" + std::string(expect_name(p.expect)) +
                    "' compares two configurations: give 'b'");
    if (m.margin <= 0 || !p.b_measure.empty())
      toml_fail(source, where + "measure",
                "'" + p.measure + "' has no margin of equivalence (measures with one: " +
                    joined(measure_names({}, true)) + ")");
  }
  if (p.size && (p.b.empty() ? kind != ClaimKind::estimate
                             : kind != ClaimKind::estimate && p.expect != Expect::greater &&
                                   p.expect != Expect::less))
    toml_fail(source, where + "size",
              "goes with 'estimate', or with greater / less against 'b'");
  if (p.size && m.yes_no)
    toml_fail(source, where + "size", "does not go with a yes/no measure (" + p.measure + ")");
  if (kind == ClaimKind::estimate && !p.size && p.published.empty())
    toml_fail(source, where + "size", "an estimate needs the seed's 'size' or 'published'");
  if (!p.published.empty() && (kind != ClaimKind::estimate || !p.b.empty()))
    toml_fail(source, where + "published", "goes with an estimate of one configuration");
  if (kind == ClaimKind::estimate && (!p.values.empty() || !p.baselines.empty()))
    toml_fail(source, where + "value", "an estimate states the seed's figure as 'size'");
}

Claim read_claim(const toml::table& t, const std::string& source, const std::string& where) {
  toml_reject_unknown(t, {"id", "text", "seed", "part", PART_KEYS}, source, where);
  Claim c;
  c.id = toml_text(t, "id", source, where, false);
  c.text = toml_text(t, "text", source, where, true);
  c.seed = toml_text(t, "seed", source, where, false);
  if (!t.get("expect")) toml_fail(source, where + "expect", "missing");
  const ClaimPart base = read_part(t, ClaimPart{}, source, where);
  c.expect = base.expect;
  if (const toml::node* parts = t.get("part")) {
    const toml::array* list = parts->as_array();
    if (!list || list->empty()) toml_fail(source, where + "part", "must be [[claim.part]] tables");
    for (std::size_t i = 0; i < list->size(); ++i) {
      const toml::table* pt = list->get(i)->as_table();
      const std::string pw = where + "part[" + std::to_string(i + 1) + "].";
      if (!pt) toml_fail(source, where + "part", "each [[claim.part]] must be a table");
      toml_reject_unknown(*pt, {PART_KEYS}, source, pw);
      ClaimPart part = read_part(*pt, base, source, pw);
      if (kind_of(part.expect) != kind_of(c.expect))
        toml_fail(source, pw + "expect", "a claim's parts must be of one kind (the claim's: " +
                                             std::string(expect_name(c.expect)) + ")");
      check_part(part, source, pw);
      c.parts.push_back(std::move(part));
    }
  } else {
    check_part(base, source, where);
    c.parts.push_back(base);
  }
  return c;
}

}  // namespace

ClaimKind kind_of(Expect e) {
  switch (e) {
    case Expect::equivalent:
    case Expect::at_least:
    case Expect::at_most:
      return ClaimKind::equivalence;
    case Expect::estimate:
      return ClaimKind::estimate;
    case Expect::describe:
      return ClaimKind::describe;
    default:
      return ClaimKind::difference;
  }
}

const char* expect_name(Expect e) {
  for (const auto& [name, x] : kExpectNames)
    if (x == e) return name;
  return "?";
}

ClaimSet parse_claims(const std::string& text, const std::string& source) {
  const toml::table doc = parse_toml_document(text, source);
  ClaimSet s;
  s.source = source;
  toml_reject_unknown(doc, {"claims", "claim"}, source, "");
  if (const toml::table* head = doc.get_as<toml::table>("claims")) {
    toml_reject_unknown(*head, {"title", "alpha"}, source, "claims.");
    s.title = toml_text(*head, "title", source, "claims.", false);
    if (const toml::node* a = head->get("alpha")) {
      const std::optional<double> x = a->value<double>();
      if (!x || !(*x > 0 && *x < 1))
        toml_fail(source, "claims.alpha", "must be a number in (0, 1)");
      s.alpha = *x;
    }
  }
  const toml::array* list = doc.get_as<toml::array>("claim");
  if (list == nullptr || list->empty())
    toml_fail(source, "claim", "missing: give at least one [[claim]]");
  for (std::size_t i = 0; i < list->size(); ++i) {
    const toml::table* t = list->get(i)->as_table();
    if (t == nullptr) toml_fail(source, "claim", "each [[claim]] must be a table");
    s.claims.push_back(read_claim(*t, source, "claim[" + std::to_string(i + 1) + "]."));
  }
  return s;
}

ClaimSet read_claims(const std::string& file) { return parse_claims(read_file(file), file); }

}  // namespace testbed::cli
