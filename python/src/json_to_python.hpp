#pragma once
/// \file
/// nlohmann::json → Python objects (dict, list, int, float, str, bool, None), as json.loads
/// would give them: the bindings hand results over in memory.

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace ancat::python {

/// A JSON value as the Python object json.loads would give.
inline pybind11::object to_python(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
      return pybind11::none();
    case nlohmann::json::value_t::boolean:
      return pybind11::bool_(value.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return pybind11::int_(value.get<long long>());
    case nlohmann::json::value_t::number_unsigned:
      return pybind11::int_(value.get<unsigned long long>());
    case nlohmann::json::value_t::number_float:
      return pybind11::float_(value.get<double>());
    case nlohmann::json::value_t::string:
      return pybind11::str(value.get<std::string>());
    case nlohmann::json::value_t::array: {
      pybind11::list list;
      for (const auto& item : value) list.append(to_python(item));
      return std::move(list);
    }
    default: {
      pybind11::dict dict;
      for (const auto& [key, item] : value.items()) dict[pybind11::str(key)] = to_python(item);
      return std::move(dict);
    }
  }
}

}  // namespace ancat::python
