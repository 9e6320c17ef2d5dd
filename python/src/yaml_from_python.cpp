// python/src/yaml_from_python.hpp
#include "python/src/yaml_from_python.hpp"

#include <yaml-cpp/yaml.h>

#include <string>

namespace grainwave::python {

namespace {

YAML::Node node_of(const py::handle& handle, const std::string& key) {
  const auto value = py::reinterpret_borrow<py::object>(handle);
  if (value.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(value)) return YAML::Node(value.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::str>(value)) return YAML::Node(value.cast<std::string>());
  // Python ints and floats (numpy's too) by their shortest exact text.
  if (py::isinstance<py::int_>(value) || py::hasattr(value, "__index__"))
    return YAML::Node(py::str(py::int_(value)).cast<std::string>());
  if (py::isinstance<py::float_>(value) || py::hasattr(value, "__float__"))
    return YAML::Node(py::repr(py::float_(value)).cast<std::string>());
  YAML::Node node;
  if (py::isinstance<py::dict>(value)) {
    node = YAML::Node(YAML::NodeType::Map);
    for (const auto item : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(item.first))
        throw py::type_error("case key " + py::repr(item.first).cast<std::string>() +
                             (key.empty() ? "" : " in '" + key + "'") + " is not a text");
      const std::string name = item.first.cast<std::string>();
      node[name] = node_of(item.second, key.empty() ? name : key + "." + name);
    }
    return node;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    node = YAML::Node(YAML::NodeType::Sequence);
    std::size_t i = 0;
    for (const py::handle item : value)
      node.push_back(node_of(item, key + "[" + std::to_string(i++) + "]"));
    return node;
  }
  throw py::type_error("case key '" + key + "': cannot write " +
                       py::repr(py::type::of(value)).cast<std::string>() +
                       " into a case (texts, numbers, booleans, lists and dicts only)");
}

}  // namespace

std::string yaml_from_python(const py::handle& value) {
  YAML::Emitter out;
  out << node_of(value, "");
  return std::string(out.c_str()) + "\n";
}

}  // namespace grainwave::python
