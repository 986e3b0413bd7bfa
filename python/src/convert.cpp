// JSON values and Python objects, both ways (configurations, counters, metrics).
#include <cmath>

#include "bindings.hpp"

namespace lvdot::python {

namespace {

// New references through the C API: a summary or metrics report holds hundreds of numbers,
// and pybind11's wrappers around each cost more than making them.
PyObject* newObject(const nlohmann::json& value) {
  using Type = nlohmann::json::value_t;
  switch (value.type()) {
    case Type::boolean:
      return PyBool_FromLong(value.get<bool>() ? 1 : 0);
    case Type::number_integer:
      return PyLong_FromLongLong(value.get<std::int64_t>());
    case Type::number_unsigned:
      return PyLong_FromUnsignedLongLong(value.get<std::uint64_t>());
    case Type::number_float: {  // non-finite as the writers write it: null
      const double v = value.get<double>();
      if (std::isfinite(v)) return PyFloat_FromDouble(v);
      Py_RETURN_NONE;
    }
    case Type::string: {  // invalid UTF-8 replaced, as the writers' dump does
      const std::string& s = value.get_ref<const std::string&>();
      return PyUnicode_DecodeUTF8(s.data(), static_cast<Py_ssize_t>(s.size()), "replace");
    }
    case Type::array: {
      PyObject* list = PyList_New(static_cast<Py_ssize_t>(value.size()));
      if (list == nullptr) return nullptr;
      Py_ssize_t i = 0;
      for (const auto& item : value) {
        PyObject* o = newObject(item);
        if (o == nullptr) {
          Py_DECREF(list);
          return nullptr;
        }
        PyList_SET_ITEM(list, i++, o);  // steals o
      }
      return list;
    }
    case Type::object: {
      PyObject* dict = PyDict_New();
      if (dict == nullptr) return nullptr;
      for (const auto& [key, item] : value.items()) {
        PyObject* o = newObject(item);
        // Keys are few and repeat in every obstacle: interned, so made once.
        PyObject* k = o ? PyUnicode_InternFromString(key.c_str()) : nullptr;
        const int failed = k ? PyDict_SetItem(dict, k, o) : -1;
        Py_XDECREF(k);
        Py_XDECREF(o);
        if (failed != 0) {
          Py_DECREF(dict);
          return nullptr;
        }
      }
      return dict;
    }
    case Type::null:
    case Type::discarded:
    case Type::binary:
      break;
  }
  Py_RETURN_NONE;
}

}  // namespace

py::object toPython(const nlohmann::json& value) {
  PyObject* o = newObject(value);
  if (o == nullptr) throw py::error_already_set();
  return py::reinterpret_steal<py::object>(o);
}

nlohmann::json fromPython(const py::handle& value, const std::string& what) {
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) return value.cast<std::int64_t>();
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [key, item] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key)) throw py::type_error(what + ": keys must be str");
      const std::string k = key.cast<std::string>();
      out[k] = fromPython(item, what + "." + k);
    }
    return out;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    nlohmann::json out = nlohmann::json::array();
    std::size_t i = 0;
    for (const auto& item : value)
      out.push_back(fromPython(item, what + "[" + std::to_string(i++) + "]"));
    return out;
  }
  // numpy arrays and scalars: their Python values.
  if (py::hasattr(value, "tolist") && py::hasattr(value, "dtype"))
    return fromPython(value.attr("tolist")(), what);
  throw py::type_error(what + ": " + py::str(value.get_type()).cast<std::string>() +
                       " is not a JSON value");
}

}  // namespace lvdot::python
