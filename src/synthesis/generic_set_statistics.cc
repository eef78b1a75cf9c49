#include "synthesis/generic_set_statistics.h"

#include <type_traits>

namespace sixbar::synthesis {
namespace {

using nlohmann::json;

// object[key] into out where it is a number of out's kind; out unchanged otherwise.
template <class T>
void take(const json& object, const char* key, T& out) {
  const auto it = object.find(key);
  if (it == object.end()) return;
  if constexpr (std::is_floating_point_v<T>) {
    if (it->is_number()) out = it->template get<T>();
  } else if constexpr (std::is_unsigned_v<T>) {
    if (it->is_number_unsigned()) out = it->template get<T>();
  } else {
    if (it->is_number_integer()) out = it->template get<T>();
  }
}

MonodromyRunStatistics monodromy_from_json(const json& o) {
  MonodromyRunStatistics m;
  take(o, "paths_tracked", m.paths_tracked);
  take(o, "paths_failed", m.paths_failed);
  take(o, "seconds", m.seconds);
  take(o, "paths_per_second", m.paths_per_second);
  if (const auto it = o.find("orbits_per_node"); it != o.end() && it->is_array())
    for (const json& v : *it)
      if (v.is_number_unsigned()) m.orbits_per_node.push_back(v.get<std::size_t>());
  take(o, "verification_loops", m.verification_loops);
  take(o, "estimate_probes", m.estimate_probes);
  take(o, "threads", m.threads);
  take(o, "remote_slots", m.remote_slots);
  take(o, "seed", m.seed);
  return m;
}

DerivationStatistics derivation_from_json(const json& o) {
  DerivationStatistics d;
  const json& from = o["derived_from"];
  if (from.is_object()) {
    take(from, "orbits", d.from_orbits);
    if (const auto it = from.find("status"); it != from.end() && it->is_string())
      d.from_status = parse_generic_set_status(it->get<std::string>());
  }
  take(o, "paths", d.paths);
  take(o, "finite_nonsingular", d.finite_nonsingular);
  take(o, "at_infinity", d.at_infinity);
  take(o, "singular", d.singular);
  take(o, "failed", d.failed);
  take(o, "duplicate_paths", d.duplicate_paths);
  take(o, "double_double", d.double_double);
  take(o, "seconds", d.seconds);
  take(o, "seed", d.seed);
  return d;
}

ClosingStatistics closing_from_json(const json& c) {
  ClosingStatistics s;
  take(c, "orbits_before", s.orbits_before);
  take(c, "orbits_after", s.orbits_after);
  take(c, "paths_tracked", s.paths_tracked);
  take(c, "paths_failed", s.paths_failed);
  take(c, "verification_loops", s.verification_loops);
  take(c, "seconds", s.seconds);
  return s;
}

}  // namespace

json to_json(const GenericSetStatistics& statistics) {
  json o = json::object();
  if (const auto& m = statistics.monodromy) {
    o.update({{"paths_tracked", m->paths_tracked},
              {"paths_failed", m->paths_failed},
              {"seconds", m->seconds},
              {"paths_per_second", m->paths_per_second},
              {"orbits_per_node", m->orbits_per_node},
              {"verification_loops", m->verification_loops},
              {"estimate_probes", m->estimate_probes},
              {"threads", m->threads},
              {"remote_slots", m->remote_slots},
              {"seed", m->seed}});
  }
  if (const auto& d = statistics.derivation) {
    json from = {{"orbits", d->from_orbits}};
    if (d->from_status) from["status"] = to_string(*d->from_status);
    o.update({{"derived_from", from},
              {"paths", d->paths},
              {"finite_nonsingular", d->finite_nonsingular},
              {"at_infinity", d->at_infinity},
              {"singular", d->singular},
              {"failed", d->failed},
              {"duplicate_paths", d->duplicate_paths},
              {"double_double", d->double_double},
              {"seconds", d->seconds},
              {"seed", d->seed}});
  }
  if (const auto& c = statistics.closing) {
    o["closed"] = {{"orbits_before", c->orbits_before},
                   {"orbits_after", c->orbits_after},
                   {"paths_tracked", c->paths_tracked},
                   {"paths_failed", c->paths_failed},
                   {"verification_loops", c->verification_loops},
                   {"seconds", c->seconds}};
  }
  return o;
}

GenericSetStatistics statistics_from_json(const json& object) {
  GenericSetStatistics s;
  if (!object.is_object()) return s;
  if (object.contains("paths_tracked")) s.monodromy = monodromy_from_json(object);
  if (object.contains("derived_from")) s.derivation = derivation_from_json(object);
  // Only a closing that recorded where it began: a resumed closing counts from there.
  if (const auto it = object.find("closed"); it != object.end() && it->is_object() && it->contains("orbits_before"))
    s.closing = closing_from_json(*it);
  return s;
}

}  // namespace sixbar::synthesis
