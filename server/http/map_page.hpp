// The live map's page, built into uavrouted from server/http/page/ (the
// files are embedded at configure time: server/CMakeLists.txt).
#pragma once

#include <span>
#include <string_view>

namespace uavroute::server {

struct PageFile {
  std::string_view path;  // "/index.html", "/map.js", ...
  std::string_view body;
};

std::span<const PageFile> page_files();

}  // namespace uavroute::server
