// A file that includes one header, named by UAVROUTE_PROBE_HEADER, built as
// part of the library it is linked to (tests/layers/CMakeLists.txt). Built
// with a header of a layer the library may use it compiles; with a header
// of a layer the design forbids it must not (docs/architecture.md).
#include UAVROUTE_PROBE_HEADER

int uavroute_layer_probe() {
  return 0;
}
