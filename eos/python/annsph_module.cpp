// Python module annsph: the ANN EOS over numpy arrays through the C interface annsph/eos.h.
// Inputs are any float64-convertible arrays of any stride (non-contiguous or non-float64 ones
// are copied once into contiguous float64); outputs have the inputs' shape. The GIL is released
// during every batch call, so Python threads may evaluate on one Eos concurrently.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "annsph/eos.h"

namespace py = pybind11;

namespace {

using In = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Out = py::array_t<double>;
using Flags = py::array_t<bool>;

py::handle g_eos_error, g_out_of_range_error, g_no_solution_error;

void check(int status) {
  if (status == ANNSPH_EOS_OK) return;
  const std::string msg = annsph_eos_last_error();
  switch (status) {
    case ANNSPH_EOS_ERR_ARGUMENT: throw py::value_error(msg);
    case ANNSPH_EOS_ERR_OUT_OF_RANGE: PyErr_SetString(g_out_of_range_error.ptr(), msg.c_str()); break;
    case ANNSPH_EOS_ERR_NO_SOLUTION: PyErr_SetString(g_no_solution_error.ptr(), msg.c_str()); break;
    default: PyErr_SetString(g_eos_error.ptr(), msg.c_str());
  }
  throw py::error_already_set();
}

std::vector<py::ssize_t> same_shape(const In& a, const In& b, const char* na, const char* nb) {
  std::vector<py::ssize_t> sa(a.shape(), a.shape() + a.ndim()), sb(b.shape(), b.shape() + b.ndim());
  if (sa != sb)
    throw py::value_error(std::string("array lengths differ: ") + na + " has " + std::to_string(a.size()) +
                          " values (ndim " + std::to_string(a.ndim()) + "), " + nb + " has " +
                          std::to_string(b.size()) + " (ndim " + std::to_string(b.ndim()) + ")");
  return sa;
}

unsigned char* flag_data(Flags& f) { return reinterpret_cast<unsigned char*>(f.mutable_data()); }

int parse_policy(const std::string& p) {
  if (p == "error") return ANNSPH_EOS_POLICY_ERROR;
  if (p == "warn") return ANNSPH_EOS_POLICY_WARN;
  if (p == "clamp") return ANNSPH_EOS_POLICY_CLAMP;
  throw py::value_error("policy: expected one of 'error', 'warn', 'clamp', got '" + p + "'");
}

class Eos {
 public:
  Eos(const std::string& path, const std::string& policy) : path_(path) {
    const int p = parse_policy(policy);
    check(annsph_eos_open(path.c_str(), p, &h_));
  }
  ~Eos() {
    if (!closed_) annsph_eos_close(h_);
  }
  Eos(const Eos&) = delete;
  Eos& operator=(const Eos&) = delete;

  // The handle stays, so later calls report "closed" from the C side.
  void close() {
    if (!closed_) check(annsph_eos_close(h_));
    closed_ = true;
  }

  py::tuple evaluate(const In& rho, const In& E) const {
    const auto shape = same_shape(rho, E, "rho", "E");
    Out P(shape), T(shape), K(shape);
    Flags in(shape);
    const size_t n = static_cast<size_t>(rho.size());
    int st;
    {
      py::gil_scoped_release nogil;
      st = annsph_eos_evaluate_batch(h_, n, rho.data(), E.data(), P.mutable_data(), T.mutable_data(),
                                     K.mutable_data(), flag_data(in), nullptr);
    }
    check(st);
    return py::make_tuple(P, T, K, in);
  }

  py::dict derivatives(const In& rho, const In& E) const {
    const auto shape = same_shape(rho, E, "rho", "E");
    Out P(shape), T(shape), K(shape), d[6] = {Out(shape), Out(shape), Out(shape), Out(shape), Out(shape), Out(shape)};
    Flags in(shape);
    const size_t n = static_cast<size_t>(rho.size());
    int st;
    {
      py::gil_scoped_release nogil;
      st = annsph_eos_evaluate_batch_derivatives(h_, n, rho.data(), E.data(), P.mutable_data(), T.mutable_data(),
                                                 K.mutable_data(), flag_data(in), d[0].mutable_data(),
                                                 d[1].mutable_data(), d[2].mutable_data(), d[3].mutable_data(),
                                                 d[4].mutable_data(), d[5].mutable_data());
    }
    check(st);
    py::dict r;
    r["P"] = P, r["T"] = T, r["K"] = K, r["in_range"] = in;
    r["dP_drho"] = d[0], r["dP_dE"] = d[1], r["dT_drho"] = d[2], r["dT_dE"] = d[3], r["dK_drho"] = d[4],
    r["dK_dE"] = d[5];
    return r;
  }

  Flags in_range(const In& rho, const In& E) const {
    const auto shape = same_shape(rho, E, "rho", "E");
    Flags in(shape);
    int st;
    {
      py::gil_scoped_release nogil;
      st = annsph_eos_in_range_batch(h_, static_cast<size_t>(rho.size()), rho.data(), E.data(), flag_data(in));
    }
    check(st);
    return in;
  }

  py::tuple inverse_T(const In& rho, const In& T) const {
    const auto shape = same_shape(rho, T, "rho", "T");
    Out E(shape), P(shape), K(shape);
    Flags ok(shape);
    int st;
    {
      py::gil_scoped_release nogil;
      st = annsph_eos_E_from_rho_T_batch(h_, static_cast<size_t>(rho.size()), rho.data(), T.data(), E.mutable_data(),
                                         P.mutable_data(), K.mutable_data(), flag_data(ok), nullptr);
    }
    check(st);
    return py::make_tuple(E, P, K, ok);
  }

  py::tuple inverse_PT(const In& P, const In& T) const {
    const auto shape = same_shape(P, T, "P", "T");
    Out rho(shape), E(shape), K(shape);
    Flags ok(shape);
    int st;
    {
      py::gil_scoped_release nogil;
      st = annsph_eos_rho_E_from_P_T_batch(h_, static_cast<size_t>(P.size()), P.data(), T.data(),
                                           rho.mutable_data(), E.mutable_data(), K.mutable_data(), flag_data(ok),
                                           nullptr);
    }
    check(st);
    return py::make_tuple(rho, E, K, ok);
  }

  py::dict box() const {
    double r0, r1, e0, e1;
    check(annsph_eos_box(h_, &r0, &r1, &e0, &e1));
    py::dict d;
    d["rho"] = py::make_tuple(r0, r1);
    d["E"] = py::make_tuple(e0, e1);
    return d;
  }

  std::string policy() const {
    int p = 0;
    check(annsph_eos_policy_of(h_, &p));
    return p == ANNSPH_EOS_POLICY_ERROR ? "error" : p == ANNSPH_EOS_POLICY_WARN ? "warn" : "clamp";
  }

  const std::string& path() const { return path_; }

 private:
  annsph_eos_t h_ = 0;
  bool closed_ = false;
  std::string path_;
};

}  // namespace

PYBIND11_MODULE(annsph, m) {
  m.doc() = "annsph ANN equation of state (rho, E) -> (P, T, K) over numpy arrays, SI units "
            "(rho kg/m^3, E J/kg, P Pa, T K, K Pa)";
  m.attr("__version__") = annsph_eos_version();
  static py::exception<Eos> eos_error(m, "EosError", PyExc_RuntimeError);
  static py::exception<int> out_of_range(m, "OutOfRangeError", eos_error.ptr());
  static py::exception<double> no_solution(m, "NoSolutionError", eos_error.ptr());
  g_eos_error = eos_error;
  g_out_of_range_error = out_of_range;
  g_no_solution_error = no_solution;

  py::class_<Eos>(m, "Eos", "One EOS file (Cu.EOS.ANNp format, FILE.json sidecar used when present).")
      .def(py::init<const std::string&, const std::string&>(), py::arg("path"), py::arg("policy") = "error",
           "Opens PATH; policy outside the training box: 'error' | 'warn' | 'clamp'. Raises EosError "
           "with the FILE:LINE message for a malformed file.")
      .def("evaluate", &Eos::evaluate, py::arg("rho"), py::arg("E"),
           "(P [Pa], T [K], K [Pa], in_range [bool]) at density rho [kg/m^3] and energy E [J/kg]")
      .def("derivatives", &Eos::derivatives, py::arg("rho"), py::arg("E"),
           "dict of P, T, K, in_range and dP_drho, dP_dE, dT_drho, dT_dE, dK_drho, dK_dE (SI)")
      .def("in_range", &Eos::in_range, py::arg("rho"), py::arg("E"), "bool array: inside the training box")
      .def("inverse_T", &Eos::inverse_T, py::arg("rho"), py::arg("T"),
           "(E [J/kg], P [Pa], K [Pa], solved [bool]) with T(rho, E) = T; NaN where there is no solution")
      .def("inverse_PT", &Eos::inverse_PT, py::arg("P"), py::arg("T"),
           "(rho [kg/m^3], E [J/kg], K [Pa], solved [bool]) with P and T given; NaN where there is no solution")
      .def_property_readonly("box", &Eos::box, "training box {'rho': (min, max), 'E': (min, max)} in SI")
      .def_property_readonly("policy", &Eos::policy)
      .def_property_readonly("path", &Eos::path)
      .def("close", &Eos::close, "Closes the file; later calls raise EosError.")
      .def("__enter__", [](Eos& e) -> Eos& { return e; }, py::return_value_policy::reference)
      .def("__exit__", [](Eos& e, py::object, py::object, py::object) { e.close(); });
}
