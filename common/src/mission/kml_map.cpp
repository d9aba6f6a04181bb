#include "cf/common/mission/kml_map.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <variant>

namespace cf {
namespace {

using tinyxml2::XMLElement;

// A problem at a line of the KML (the message starts with the line, the caller makes a diagnostic).
struct KmlProblem {
  int line = 0;
  std::string message;
};
template <typename T>
using KmlResult = std::variant<T, KmlProblem>;

// "lon,lat[,alt] lon,lat[,alt] ..." (whitespace between tuples).
KmlResult<std::vector<GeoPoint>> coordinates(const XMLElement* e) {
  std::vector<GeoPoint> out;
  const char* text = e->GetText();
  std::istringstream in(text != nullptr ? text : "");
  for (std::string tuple; in >> tuple;) {
    double v[3] = {0, 0, 0};
    int n = 0;
    std::istringstream t(tuple);
    for (std::string part; n < 3 && std::getline(t, part, ',');) {
      char* end = nullptr;
      v[n] = std::strtod(part.c_str(), &end);
      if (end == part.c_str() || *end != '\0') {
        return KmlProblem{e->GetLineNum(), "coordinates: '" + tuple + "' is not lon,lat[,alt]"};
      }
      ++n;
    }
    if (n < 2) return KmlProblem{e->GetLineNum(), "coordinates: '" + tuple + "' is not lon,lat[,alt]"};
    out.push_back(GeoPoint{v[1], v[0], v[2]});
  }
  if (out.empty()) return KmlProblem{e->GetLineNum(), "coordinates: empty"};
  return out;
}

double highest_altitude(const std::vector<GeoPoint>& points) {
  double top = -std::numeric_limits<double>::infinity();
  for (const auto& g : points) top = std::max(top, g.alt);
  return top;
}

const XMLElement* find(const XMLElement* e, const char* name) {
  for (const XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
    if (std::string(c->Name()) == name) return c;
    if (const XMLElement* deeper = find(c, name)) return deeper;
  }
  return nullptr;
}

// nullopt: a placemark without geometry (legal KML: a name or a note), which no map needs.
KmlResult<std::optional<KmlPlacemark>> placemark(const XMLElement* p) {
  KmlPlacemark out;
  out.line = p->GetLineNum();
  if (const XMLElement* name = p->FirstChildElement("name"); name != nullptr && name->GetText() != nullptr) {
    out.name = name->GetText();
    const std::size_t start = out.name.find_first_not_of(" \t");
    if (start != std::string::npos && std::isdigit(static_cast<unsigned char>(out.name[start]))) {
      out.code = static_cast<KmlCode>(std::atoi(out.name.c_str() + start));
    }
  }
  const XMLElement* geometry = nullptr;
  if ((geometry = find(p, "Polygon")) != nullptr) {
    out.geometry = KmlGeometry::Polygon;
    const XMLElement* outer = find(geometry, "outerBoundaryIs");
    geometry = outer != nullptr ? outer : geometry;
  } else if ((geometry = find(p, "LineString")) != nullptr) {
    out.geometry = KmlGeometry::LineString;
  } else if ((geometry = find(p, "Point")) != nullptr) {
    out.geometry = KmlGeometry::Point;
  } else {
    return std::optional<KmlPlacemark>{};
  }
  if (const XMLElement* mode = find(p, "altitudeMode"); mode != nullptr && mode->GetText() != nullptr) {
    const std::string m = mode->GetText();
    if (m == "relativeToGround") {
      out.altitude_mode = KmlAltitudeMode::RelativeToGround;
    } else if (m == "absolute") {
      out.altitude_mode = KmlAltitudeMode::Absolute;
    } else if (m != "clampToGround") {
      return KmlProblem{mode->GetLineNum(),
                        "altitudeMode: '" + m + "' is not clampToGround, relativeToGround or absolute"};
    }
  }
  if (const XMLElement* data = find(p, "ExtendedData")) {
    for (const XMLElement* d = data->FirstChildElement("Data"); d != nullptr; d = d->NextSiblingElement("Data")) {
      const char* name = d->Attribute("name");
      const XMLElement* value = d->FirstChildElement("value");
      if (name == nullptr || std::string(name) != "floor") continue;
      const char* text = value != nullptr ? value->GetText() : nullptr;
      char* end = nullptr;
      const double floor = text != nullptr ? std::strtod(text, &end) : 0.0;
      if (text == nullptr || end == text || *end != '\0' || !std::isfinite(floor)) {
        return KmlProblem{d->GetLineNum(),
                          "Data floor: '" + std::string(text != nullptr ? text : "") + "' is not a number of metres"};
      }
      out.floor = floor;
    }
  }
  const XMLElement* coords = find(geometry, "coordinates");
  if (coords == nullptr) return KmlProblem{geometry->GetLineNum(), "coordinates missing"};
  auto points = coordinates(coords);
  if (auto* problem = std::get_if<KmlProblem>(&points)) return *problem;
  out.points = std::move(std::get<std::vector<GeoPoint>>(points));
  if (out.geometry == KmlGeometry::Polygon) {
    const auto& f = out.points.front();
    const auto& b = out.points.back();
    if (out.points.size() > 1 && f.lat == b.lat && f.lon == b.lon) out.points.pop_back();  // the closing repeat
    if (out.points.size() < 3) {
      return KmlProblem{coords->GetLineNum(), "a polygon needs at least three points"};
    }
  }
  if (out.floor) {
    if (out.altitude_mode == KmlAltitudeMode::ClampToGround) {
      return KmlProblem{out.line,
                        "Data floor: needs altitudeMode relativeToGround or absolute (the polygon's "
                        "altitudes are its ceiling)"};
    }
    const double top = highest_altitude(out.points);
    if (top <= *out.floor) {
      std::ostringstream m;
      m << "Data floor: " << *out.floor << " m is not below the polygon's highest altitude " << top << " m";
      return KmlProblem{coords->GetLineNum(), m.str()};
    }
  }
  return std::optional<KmlPlacemark>(std::move(out));
}

void collect(const XMLElement* e, KmlMap& map, std::optional<KmlProblem>& problem) {
  for (const XMLElement* c = e->FirstChildElement(); c != nullptr && !problem; c = c->NextSiblingElement()) {
    if (std::string(c->Name()) == "Placemark") {
      auto p = placemark(c);
      if (auto* bad = std::get_if<KmlProblem>(&p)) {
        problem = *bad;
        return;
      }
      if (auto& found = std::get<std::optional<KmlPlacemark>>(p)) map.placemarks.push_back(std::move(*found));
    } else {
      collect(c, map, problem);
    }
  }
}

}  // namespace

std::optional<KmlMap> parse_kml(const std::string& text, const std::string& source, const std::string& key_path,
                                Diagnostics& diags) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    diags.push_back({source, doc.ErrorLineNum(), key_path, std::string("not valid XML: ") + doc.ErrorStr()});
    return std::nullopt;
  }
  const XMLElement* root = doc.RootElement();
  if (root == nullptr || std::string(root->Name()) != "kml") {
    diags.push_back({source, root != nullptr ? root->GetLineNum() : 1, key_path, "the root element is not <kml>"});
    return std::nullopt;
  }
  KmlMap map;
  std::optional<KmlProblem> problem;
  collect(root, map, problem);
  if (problem) {
    diags.push_back({source, problem->line, key_path, problem->message});
    return std::nullopt;
  }
  return map;
}

int add_kml_to_map(const KmlMap& kml, const LocalFrame& frame, MapSpec& map) {
  int taken = 0;
  auto local = [&](const KmlPlacemark& p) {
    std::vector<Vec3> out;
    for (const auto& g : p.points) {
      Vec3 v = frame.to_enu(g);
      v.z() = 0.0;  // the map is drawn on the ground
      out.push_back(v);
    }
    return out;
  };
  auto id = [](const KmlPlacemark& p, const char* kind) {
    return std::string(kind) + "-line" + std::to_string(p.line);
  };
  for (const auto& p : kml.placemarks) {
    switch (p.code) {
      case KmlCode::TakeOffLanding:
      case KmlCode::EmergencyLanding:
        if (p.geometry != KmlGeometry::Point) break;
        map.landing_sites.push_back(
            {id(p, p.code == KmlCode::TakeOffLanding ? "kml-base" : "kml-emergency"), local(p).front()});
        ++taken;
        break;
      case KmlCode::NoFlyZone:
      case KmlCode::PrivateArea: {
        if (p.geometry != KmlGeometry::Polygon) break;
        NoFlyZone zone{id(p, p.code == KmlCode::NoFlyZone ? "kml-no-fly" : "kml-private"), local(p)};
        if (p.altitude_mode != KmlAltitudeMode::ClampToGround) {
          // Heights above the origin: relative ones stand on the (flat) ground at the origin.
          const double base = p.altitude_mode == KmlAltitudeMode::Absolute ? -frame.origin().alt : 0.0;
          zone.ceiling = highest_altitude(p.points) + base;
          if (p.floor) zone.floor = *p.floor + base;
        }
        map.no_fly_zones.push_back(zone);
        ++taken;
        break;
      }
      case KmlCode::Geofence:
        if (p.geometry != KmlGeometry::Polygon) break;
        map.geofence = local(p);
        ++taken;
        break;
      default:
        break;
    }
  }
  return taken;
}

}  // namespace cf
