#include "clients/cli/svg_render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "core/types.hpp"

namespace uavroute::cli {

namespace {

using protocol::Coord;
using protocol::MapView;

constexpr const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                    "#17becf", "#8c564b", "#e377c2", "#bcbd22", "#7f7f7f"};

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// Local metres of a view's coordinate (geographic: around the origin).
class Projection {
 public:
  explicit Projection(const MapView& v) : geo_(v.geographic) {
    if (geo_ && v.origin) o_ = {v.origin->lon, v.origin->lat};
  }
  Point metres(const Coord& c) const {
    if (!geo_) return {c[0], c[1]};
    constexpr double kMetresPerDegree = 111'320.0;
    return {(c[0] - o_[0]) * std::cos(o_[1] * kPi / 180.0) * kMetresPerDegree,
            (c[1] - o_[1]) * kMetresPerDegree};
  }

 private:
  bool geo_;
  Coord o_{0.0, 0.0};
};

// Metres to the picture, north up, with a margin.
class Canvas {
 public:
  Canvas(const std::vector<Point>& pts, int w, int h) : w_(w), h_(h) {
    for (const Point& p : pts) {
      lo_.x = std::min(lo_.x, p.x), lo_.y = std::min(lo_.y, p.y);
      hi_.x = std::max(hi_.x, p.x), hi_.y = std::max(hi_.y, p.y);
    }
    if (pts.empty()) lo_ = {0, 0}, hi_ = {1, 1};
    const double span = std::max({hi_.x - lo_.x, hi_.y - lo_.y, 1.0});
    scale_ = std::min((w - 2 * kMargin) / std::max(hi_.x - lo_.x, span * 0.01),
                      (h - 2 * kMargin - kTitle) / std::max(hi_.y - lo_.y, span * 0.01));
  }
  double x(const Point& p) const { return kMargin + (p.x - lo_.x) * scale_; }
  double y(const Point& p) const { return h_ - kMargin - (p.y - lo_.y) * scale_; }
  double scale() const { return scale_; }
  int width() const { return w_; }
  int height() const { return h_; }

 private:
  static constexpr double kMargin = 40.0, kTitle = 30.0;
  int w_, h_;
  Point lo_{1e300, 1e300}, hi_{-1e300, -1e300};
  double scale_ = 1.0;
};

// A scale bar of a round length about a fifth of the picture.
void scale_bar(std::ostringstream& out, const Canvas& c) {
  const double want = c.width() / 5.0 / c.scale();
  double bar = std::pow(10.0, std::floor(std::log10(want)));
  for (double f : {5.0, 2.0})
    if (bar * f <= want) {
      bar *= f;
      break;
    }
  const double px = bar * c.scale(), y0 = c.height() - 15.0;
  out << "<g class=\"scale\"><line x1=\"40\" y1=\"" << y0 << "\" x2=\"" << num(40 + px)
      << "\" y2=\"" << y0 << "\" stroke=\"#333\" stroke-width=\"3\"/>"
      << "<text x=\"" << num(45 + px) << "\" y=\"" << y0 + 4 << "\" font-size=\"12\">"
      << (bar >= 1000 ? num(bar / 1000) + " km" : num(bar) + " m") << "</text></g>\n";
}

}  // namespace

std::string render_svg(const MapView& v, const SvgOptions& o) {
  const Projection proj(v);
  std::vector<Point> all;
  for (const auto& r : v.routes)
    for (const Coord& c : r.line)
      all.push_back(proj.metres(c));
  for (const auto& u : v.uavs)
    all.push_back(proj.metres(u.at)), all.push_back(proj.metres(u.home));
  for (const auto& d : v.destinations)
    all.push_back(proj.metres(d.at));
  const Canvas c(all, o.width, o.height);
  std::map<std::string, std::string> colour;
  for (std::size_t i = 0; i < v.uavs.size(); ++i)
    colour[v.uavs[i].id] = kPalette[i % std::size(kPalette)];
  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << o.width << "\" height=\""
      << o.height << "\" viewBox=\"0 0 " << o.width << ' ' << o.height
      << "\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" "
         "fill=\"#f8f8f4\"/>\n";
  const double gap = v.lower_bound > 0 ? (v.cost / v.lower_bound - 1.0) * 100.0 : 0.0;
  out << "<text x=\"40\" y=\"24\" font-size=\"16\">" << escape(v.mission)
      << (v.version ? "  version " + std::to_string(*v.version) : std::string()) << "  cost "
      << num(v.cost) << " m  lower bound " << num(v.lower_bound) << " m  gap " << num(gap)
      << "%</text>\n";
  for (const auto& r : v.routes) {
    out << "<polyline class=\"route\" data-uav=\"" << escape(r.uav) << "\" fill=\"none\" stroke=\""
        << colour[r.uav] << "\" stroke-width=\"2\" points=\"";
    for (const Coord& q : r.line) {
      const Point p = proj.metres(q);
      out << num(c.x(p)) << ',' << num(c.y(p)) << ' ';
    }
    out << "\"/>\n";
  }
  for (const auto& d : v.destinations) {
    const Point p = proj.metres(d.at);
    if (d.uav.empty()) {
      out << "<path class=\"unassigned\" d=\"M" << num(c.x(p) - 4) << ',' << num(c.y(p) - 4)
          << "l8,8m0,-8l-8,8\" stroke=\"#888\" stroke-width=\"2\"/>\n";
    } else {
      out << "<circle class=\"destination\" cx=\"" << num(c.x(p)) << "\" cy=\"" << num(c.y(p))
          << "\" r=\"3.5\" fill=\"" << colour[d.uav] << "\"/>\n";
    }
    if (o.labels) {
      out << "<text x=\"" << num(c.x(p) + 5) << "\" y=\"" << num(c.y(p) - 4)
          << "\" font-size=\"9\" fill=\"#555\">" << escape(d.id) << "</text>\n";
    }
  }
  for (const auto& u : v.uavs) {
    const Point h = proj.metres(u.home), p = proj.metres(u.at);
    // The heading on the picture: degrees from north clockwise, or radians from +x.
    const double deg = v.geographic ? u.heading : 90.0 - u.heading * 180.0 / kPi;
    out << "<rect class=\"home\" x=\"" << num(c.x(h) - 5) << "\" y=\"" << num(c.y(h) - 5)
        << "\" width=\"10\" height=\"10\" fill=\"none\" stroke=\"" << colour[u.id] << "\"/>\n"
        << "<path class=\"uav\" data-uav=\"" << escape(u.id)
        << "\" d=\"M0,-10L6,7L0,3L-6,7Z\" fill=\"" << colour[u.id] << "\" transform=\"translate("
        << num(c.x(p)) << ',' << num(c.y(p)) << ") rotate(" << num(deg) << ")\"/>\n"
        << "<text x=\"" << num(c.x(p) + 9) << "\" y=\"" << num(c.y(p) + 14)
        << "\" font-size=\"12\" font-weight=\"bold\" fill=\"" << colour[u.id] << "\">"
        << escape(u.id) << "</text>\n";
  }
  scale_bar(out, c);
  out << "</svg>\n";
  return out.str();
}

}  // namespace uavroute::cli
