#include <fstream>
#include <sstream>
#include <stdexcept>

#include "server/http/map_http.hpp"
#include "server/http/map_page.hpp"

namespace uavroute::server {

namespace {

std::string type_of(const std::string& path) {
  const auto ends = [&](const char* suffix) {
    const std::string s(suffix);
    return path.size() >= s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0;
  };
  if (ends(".html")) return "text/html; charset=utf-8";
  if (ends(".js")) return "text/javascript; charset=utf-8";
  if (ends(".css")) return "text/css; charset=utf-8";
  if (ends(".png")) return "image/png";
  return "application/octet-stream";
}

}  // namespace

MapFiles MapFiles::load(const std::string& leaflet_dir) {
  MapFiles f;
  for (const PageFile& p : page_files())
    f.by_path[std::string(p.path)] = {type_of(std::string(p.path)), std::string(p.body)};
  // Leaflet as Debian installs it, read once at start; a page without it
  // would be blank, so its absence stops the start.
  for (const char* name :
       {"leaflet.js", "leaflet.css", "images/layers.png", "images/layers-2x.png"}) {
    const std::string file = leaflet_dir + "/" + name;
    std::ifstream in(file, std::ios::binary);
    if (!in) {
      throw std::runtime_error("--http: " + file +
                               " is missing: the live map needs Leaflet (Debian package "
                               "libjs-leaflet), or --http-leaflet DIR where it is");
    }
    std::ostringstream body;
    body << in.rdbuf();
    f.by_path[std::string("/leaflet/") + name] = {type_of(name), body.str()};
  }
  return f;
}

}  // namespace uavroute::server
