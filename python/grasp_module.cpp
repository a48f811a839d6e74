// grasp._grasp: the Python binding of grasp's public headers (issue 9, docs in
// python/grasp/__init__.py and the stubs __init__.pyi). Public headers only, like the CLI.
//
// Number kinds, as everywhere in grasp: exact numbers are fractions.Fraction, enclosures
// (lo, hi) pairs of floats rounded outward (lo <= every member <= hi), floats are float.
// Long computations run in a worker thread with the GIL released; the calling thread
// polls PyErr_CheckSignals, so Ctrl-C sets OptimizeOptions::cancel and raises
// KeyboardInterrupt once the worker has stopped.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <future>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "grasp/certify.hpp"
#include "grasp/error.hpp"
#include "grasp/experiment.hpp"
#include "grasp/friction.hpp"
#include "grasp/friction_optimize.hpp"
#include "grasp/generate.hpp"
#include "grasp/grasp.hpp"
#include "grasp/mf.hpp"
#include "grasp/number.hpp"
#include "grasp/optimize.hpp"
#include "grasp/output.hpp"
#include "grasp/polygon.hpp"
#include "grasp/result_json.hpp"

namespace py = pybind11;
using grasp::ErrorCode;
using grasp::InputError;
using grasp::Rational;

namespace {

using PolygonPtr = std::shared_ptr<grasp::Polygon>;  // never modified after construction

PyObject* g_input_error = nullptr;        // grasp.InputError (a ValueError)
PyObject* g_certificate_error = nullptr;  // grasp.CertificateError (an InputError)

// ---- numbers ---------------------------------------------------------------------------
// Module-level Python objects are leaked on purpose: destroying them after the
// interpreter has finalized would touch Python without the GIL.
py::object fraction_type() {
  static py::object* f = new py::object(py::module_::import("fractions").attr("Fraction"));
  return *f;
}

py::object py_int(const grasp::Integer& z) {
  return py::reinterpret_steal<py::object>(PyLong_FromString(z.get_str().c_str(), nullptr, 10));
}

py::object fraction(const Rational& q) { return fraction_type()(py_int(q.get_num()), py_int(q.get_den())); }

py::tuple enclosure(const grasp::Interval& x) { return py::make_tuple(x.lower(), x.upper()); }

py::tuple point(const grasp::Point& p) { return py::make_tuple(fraction(p.x), fraction(p.y)); }

py::object json_to_py(const nlohmann::ordered_json& j) {
  static py::object* loads = new py::object(py::module_::import("json").attr("loads"));
  return (*loads)(j.dump());
}

[[noreturn]] void bad_number(const std::string& what, const std::string& why) {
  throw InputError(ErrorCode::BadNumber, "invalid " + what + ": " + why);
}

// An exact rational from a Python number: int, float (its exact binary value), str
// (a decimal or p/q, read exactly), fractions.Fraction, NumPy integers and floats.
Rational to_rational(py::handle h, const std::string& what) {
  if (PyBool_Check(h.ptr())) bad_number(what, "a bool is not a number");
  if (py::isinstance(h, fraction_type())) {
    const std::string num = py::str(h.attr("numerator")), den = py::str(h.attr("denominator"));
    return grasp::parse_rational(num + "/" + den, what);
  }
  if (py::isinstance<py::str>(h)) return grasp::parse_rational(h.cast<std::string>(), what);
  if (PyLong_Check(h.ptr())) return grasp::parse_rational(py::str(h).cast<std::string>(), what);
  if (PyFloat_Check(h.ptr()) || py::isinstance(h, py::module_::import("numpy").attr("floating"))) {
    const double d = py::float_(py::reinterpret_borrow<py::object>(h));
    if (!std::isfinite(d)) bad_number(what, "not finite");
    return Rational(d);  // exact: every finite double is a dyadic rational
  }
  if (py::isinstance(h, py::module_::import("numpy").attr("integer")))
    return grasp::parse_rational(py::str(h.attr("__index__")()).cast<std::string>(), what);
  bad_number(what, "unsupported type " + py::str(py::type::handle_of(h).attr("__name__")).cast<std::string>());
}

std::vector<grasp::Point> to_points(py::object obj) {
  std::vector<grasp::Point> pts;
  auto coord = [](std::size_t i, int c) { return "vertex " + std::to_string(i) + (c ? " y" : " x"); };
  if (py::isinstance<py::array>(obj)) {
    py::array a = py::reinterpret_borrow<py::array>(obj);
    if (a.ndim() != 2 || a.shape(1) != 2)
      throw InputError(ErrorCode::BadSyntax, "a vertex array must have shape (n, 2)");
    const char kind = a.dtype().kind();
    if (kind == 'f') {
      auto d = py::array_t<double, py::array::forcecast>::ensure(a);  // float16/32 widen exactly
      auto v = d.unchecked<2>();
      for (py::ssize_t i = 0; i < v.shape(0); ++i) {
        grasp::Point p;
        for (int c = 0; c < 2; ++c) {
          if (!std::isfinite(v(i, c)))
            throw InputError(ErrorCode::BadNumber, "invalid " + coord(i, c) + ": not finite", {std::size_t(i)});
          (c ? p.y : p.x) = Rational(v(i, c));
        }
        pts.push_back(p);
      }
      return pts;
    }
    if (kind != 'i' && kind != 'u' && kind != 'O')
      throw InputError(ErrorCode::BadNumber, "a vertex array must hold numbers (dtype kind f, i, u or O)");
    obj = a.attr("tolist")();  // integers and objects: exactly, element by element
  }
  if (py::isinstance<py::str>(obj) || !py::hasattr(obj, "__iter__"))
    throw InputError(ErrorCode::BadSyntax, "vertices must be a sequence of (x, y) pairs or an (n, 2) array");
  std::size_t i = 0;
  for (py::handle v : obj) {
    if (py::isinstance<py::str>(v) || !py::hasattr(v, "__len__") || py::len(v) != 2)
      throw InputError(ErrorCode::BadSyntax, "vertex " + std::to_string(i) + " is not a pair (x, y)", {i});
    py::sequence s = py::reinterpret_borrow<py::sequence>(v);
    try {
      pts.push_back({to_rational(s[0], coord(i, 0)), to_rational(s[1], coord(i, 1))});
    } catch (const InputError& e) {  // name the vertex in `indices` too
      throw InputError(e.code(), e.what(), {i});
    }
    ++i;
  }
  return pts;
}

// ---- running long computations ---------------------------------------------------------
// f() in a worker thread with the GIL released; Ctrl-C (a pending signal) sets *cancel,
// waits for the worker, then raises the signal's exception (KeyboardInterrupt).
template <class F>
auto interruptible(F f, std::atomic<bool>* cancel) -> decltype(f()) {
  using R = decltype(f());
  std::packaged_task<R()> task(std::move(f));
  std::future<R> fut = task.get_future();
  PyObject *et = nullptr, *ev = nullptr, *etb = nullptr;
  {
    py::gil_scoped_release release;
    std::thread worker(std::move(task));
    while (fut.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready) {
      py::gil_scoped_acquire acquire;
      if (!et && PyErr_CheckSignals() != 0) {
        PyErr_Fetch(&et, &ev, &etb);
        if (cancel) cancel->store(true);
      }
    }
    worker.join();
  }
  if (et) {
    PyErr_Restore(et, ev, etb);
    throw py::error_already_set();
  }
  return fut.get();
}

// ---- the Python-side objects ----------------------------------------------------------
struct Evaluation {
  PolygonPtr P;
  grasp::GraspQuality q;
};

struct FrictionEvaluation {
  PolygonPtr P;
  grasp::FrictionQuality q;
};

struct Result {
  PolygonPtr P;
  grasp::OptimizeResult r;
  py::dict to_dict() const { return json_to_py(grasp::to_json(*P, r)); }
};

struct FrictionOptimum {
  PolygonPtr P;
  grasp::FrictionOptimizeOptions o;
  grasp::FrictionOptimizeResult r;
};

struct Complex {
  PolygonPtr P;
  grasp::complex::CellComplex X;
  bool faces = true;
};

py::object opt_fraction(bool present, const Rational& q) { return present ? fraction(q) : py::none(); }

const char* sign_char(grasp::Sign s) {
  return s == grasp::Sign::Positive ? "+" : (s == grasp::Sign::Negative ? "-" : "0");
}

py::object pattern(int sigma) { return sigma > 0 ? py::str("+") : (sigma < 0 ? py::str("-") : py::object(py::none())); }

grasp::Finger to_finger(const grasp::Polygon& P, py::handle f, std::size_t j) {
  if (py::isinstance<py::str>(f)) return grasp::parse_finger(f.cast<std::string>(), P);
  if (!py::hasattr(f, "__len__") || py::len(f) != 2)
    throw InputError(ErrorCode::BadFinger, "finger " + std::to_string(j) + " is not (edge, s) or 'edge:s'", {j});
  py::sequence s = py::reinterpret_borrow<py::sequence>(f);
  if (!PyLong_Check(s[0].ptr()) && !py::isinstance(s[0], py::module_::import("numpy").attr("integer")))
    throw InputError(ErrorCode::BadFinger, "finger " + std::to_string(j) + ": the edge must be an integer", {j});
  const std::string edge = py::str(s[0].attr("__index__")());
  return grasp::parse_finger(edge + ":" + grasp::to_string(to_rational(s[1], "finger " + std::to_string(j) + " s")), P);
}

unsigned threads_arg(int threads) {
  if (threads < 0 || threads > 256) throw InputError(ErrorCode::BadOption, "threads must lie in 0..256");
  return threads ? unsigned(threads) : std::max(1u, std::thread::hardware_concurrency());
}

Result optimize(const PolygonPtr& P, const std::string& metric, const std::string& method, py::object certificate,
                int threads, py::object gap, int resolution, unsigned long precision, bool exact, double rel_accuracy) {
  // The same checks and messages as `grasp optimize` (src/cli/cmd_optimize.cpp).
  grasp::OptimizeOptions o;
  if (metric != "w" && metric != "f") throw InputError(ErrorCode::BadOption, "metric must be w or f");
  o.metric = metric == "w" ? grasp::Metric::W : grasp::Metric::F;
  o.method = method;
  if (resolution < 2 || resolution > 2000) throw InputError(ErrorCode::BadOption, "resolution must lie in 2..2000");
  o.resolution = resolution;
  if (precision < 32 || precision > 65536) throw InputError(ErrorCode::BadOption, "precision must lie in 32..65536");
  o.precision = precision;
  if (!(rel_accuracy > 0 && rel_accuracy < 1)) throw InputError(ErrorCode::BadOption, "rel_accuracy must lie in (0, 1)");
  o.rel_accuracy = rel_accuracy;
  o.exact_mw = exact;
  if (exact && o.metric != grasp::Metric::W) throw InputError(ErrorCode::BadOption, "exact applies to metric w");
  o.threads = threads_arg(threads);
  if (!certificate.is_none()) o.certificate_path = py::str(certificate);  // str or os.PathLike
  if (!certificate.is_none() && py::hasattr(certificate, "__fspath__"))
    o.certificate_path = py::str(certificate.attr("__fspath__")());
  if (!gap.is_none()) {
    o.gap = gap.cast<double>();
    if (!(o.gap >= 1e-30 && o.gap <= 1e-3)) throw InputError(ErrorCode::BadOption, "gap must lie in 1e-30..1e-3");
    if (o.metric != grasp::Metric::W) throw InputError(ErrorCode::BadOption, "gap applies to metric w only");
  }
  if (!o.certificate_path.empty() && o.method != "global")
    throw InputError(ErrorCode::BadOption, "a certificate needs method global");
  std::atomic<bool> cancel{false};
  o.cancel = &cancel;
  Result res{P, interruptible([&] { return grasp::optimize(*P, o); }, &cancel)};
  return res;
}

FrictionOptimum optimize_friction(const PolygonPtr& P, py::object mu_obj, int fingers, py::object certificate,
                                  int threads, unsigned long precision) {
  // The same checks and messages as `grasp optimize --friction` (src/cli/cmd_optimize.cpp).
  grasp::FrictionOptimizeOptions o;
  o.mu = to_rational(mu_obj, "friction coefficient");
  if (grasp::sign(o.mu) < 0) throw InputError(ErrorCode::BadOption, "friction must be >= 0, got " + grasp::to_string(o.mu));
  if (fingers < 2 || fingers > 4)
    throw InputError(ErrorCode::BadOption, "fingers must lie in 2..4, got " + std::to_string(fingers));
  o.fingers = fingers;
  if (precision < 32 || precision > 65536) throw InputError(ErrorCode::BadOption, "precision must lie in 32..65536");
  o.precision = precision;
  o.threads = threads_arg(threads);
  if (!certificate.is_none()) o.certificate_path = py::str(certificate);
  std::atomic<bool> cancel{false};
  o.cancel = &cancel;
  FrictionOptimum res{P, o, interruptible([&] { return grasp::optimize_friction(*P, o); }, &cancel)};
  res.o.cancel = nullptr;
  return res;
}

std::string fspath(py::handle p) {
  if (py::isinstance<py::str>(p)) return p.cast<std::string>();
  if (py::hasattr(p, "__fspath__")) return py::str(p.attr("__fspath__")());
  throw InputError(ErrorCode::BadOption, "a path must be a str or os.PathLike");
}

py::dict certify_result(const grasp::certify::Result& r) {
  py::dict d;
  d["certified"] = r.certified;
  d["check"] = r.certified ? py::object(py::none()) : py::object(py::str(r.check));
  d["data"] = r.data;
  d["lo"] = opt_fraction(r.have_interval, r.lo);
  d["hi"] = opt_fraction(r.have_interval, r.hi);
  d["epsilon"] = opt_fraction(r.have_interval, r.epsilon);
  d["seconds"] = r.seconds;
  d["summary"] = r.summary();
  d["json"] = r.json();
  return d;
}

// InputError -> grasp.InputError(message) with .code (the CLI's name, e.g. "bad-number")
// and .indices (a list of ints).
void raise_input_error(PyObject* type, const InputError& e) {
  py::object exc = py::reinterpret_borrow<py::object>(type)(py::str(e.what()));
  exc.attr("code") = grasp::error_code_name(e.code());
  exc.attr("indices") = py::cast(e.indices());
  PyErr_SetObject(type, exc.ptr());
}

}  // namespace

PYBIND11_MODULE(_grasp, m) {
  m.doc() = "grasp's C++ core (see the package grasp for the documented API).";

  g_input_error = PyErr_NewExceptionWithDoc(
      "grasp.InputError",
      "Bad input: a polygon, finger, option or file that grasp rejects. `code` is the CLI's\n"
      "error name (e.g. 'bad-number', 'self-intersection'); `indices` the offending vertex,\n"
      "edge, finger or line numbers.",
      PyExc_ValueError, nullptr);
  g_certificate_error = PyErr_NewExceptionWithDoc(
      "grasp.CertificateError",
      "A certificate that cannot be read or does not have the documented shape, or (with\n"
      "certify(..., check=True)) one the checker rejects; `result` then holds the verdict.",
      g_input_error, nullptr);
  m.attr("InputError") = py::handle(g_input_error);
  m.attr("CertificateError") = py::handle(g_certificate_error);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise_input_error(g_input_error, e);
    } catch (const grasp::Cancelled&) {
      PyErr_SetString(PyExc_KeyboardInterrupt, "grasp: computation cancelled");
    }
  });

  // ---- Polygon ----
  py::class_<grasp::Polygon, std::shared_ptr<grasp::Polygon>>(m, "Polygon", R"doc(
A simple polygon with exact rational vertices, stored counter-clockwise (MATH.md §1).

Polygon(vertices): vertices is a sequence of (x, y) pairs or an (n, 2) NumPy array.
Coordinates may be int, float or NumPy floats (each taken at its exact binary value),
str (a decimal or "p/q", read exactly) or fractions.Fraction. Clockwise input is
reversed and consecutive collinear vertices merged (see `warnings`). Invalid input
raises grasp.InputError with the CLI's error code.)doc")
      .def(py::init([](py::object vertices) {
             return std::make_shared<grasp::Polygon>(grasp::Polygon::from_vertices(to_points(vertices)));
           }),
           py::arg("vertices"))
      .def_static(
          "read",
          [](py::object path) { return std::make_shared<grasp::Polygon>(grasp::load_polygon(fspath(path))); },
          py::arg("path"),
          "Reads a polygon file (text 'x y' lines or JSON {\"vertices\": ...}), exactly, as the CLI does.")
      .def("__len__", &grasp::Polygon::size, "The number of (stored) vertices.")
      .def_property_readonly(
          "vertices",
          [](const grasp::Polygon& P) {
            py::array_t<double> a({py::ssize_t(P.size()), py::ssize_t(2)});
            auto v = a.mutable_unchecked<2>();
            for (std::size_t i = 0; i < P.size(); ++i) {
              v(i, 0) = grasp::to_double(P.vertices()[i].x);
              v(i, 1) = grasp::to_double(P.vertices()[i].y);
            }
            return a;
          },
          "The stored counter-clockwise vertices as an (n, 2) float64 array (floats, rounded to nearest).")
      .def_property_readonly(
          "exact_vertices",
          [](const grasp::Polygon& P) {
            py::list l;
            for (const auto& p : P.vertices()) l.append(point(p));
            return l;
          },
          "The stored counter-clockwise vertices as a list of (Fraction, Fraction) (exact).")
      .def_property_readonly("area", [](const grasp::Polygon& P) { return fraction(P.area()); }, "The area (exact Fraction).")
      .def_property_readonly("centroid", [](const grasp::Polygon& P) { return point(P.centroid()); },
                             "The centroid (Fraction, Fraction), exact.")
      .def_property_readonly("polar_moment", [](const grasp::Polygon& P) { return fraction(P.polar_moment()); },
                             "J, the polar moment of area about the centroid (exact Fraction).")
      .def_property_readonly("rho2", [](const grasp::Polygon& P) { return fraction(P.rho2()); },
                             "rho^2 = J / A, the squared radius of gyration (exact Fraction).")
      .def_property_readonly("rho", [](const grasp::Polygon& P) { return enclosure(P.rho()); },
                             "rho as an enclosure (lo, hi) of floats rounded outward.")
      .def_property_readonly("rational_normal", &grasp::Polygon::rational_normal,
                             "True when every edge has rational length (then qualities are exact rationals).")
      .def_property_readonly("warnings", &grasp::Polygon::warnings, "What was changed on input (reversal, merges).")
      .def_property_readonly("reversed", &grasp::Polygon::reversed, "True when the input was clockwise.")
      .def_property_readonly("input_index", &grasp::Polygon::input_index,
                             "The input index of each stored vertex (after reversal and merging).")
      .def("__repr__", [](const grasp::Polygon& P) {
        return "<grasp.Polygon with " + std::to_string(P.size()) + " vertices, area " + grasp::to_string(P.area()) + ">";
      });

  // ---- eval ----
  py::class_<Evaluation>(m, "Evaluation", "The quality of one four-finger grasp (Polygon.eval).")
      .def_property_readonly("force_closure", [](const Evaluation& e) { return e.q.closure.force_closure; },
                             "Exact force-closure verdict.")
      .def_property_readonly("sign_pattern", [](const Evaluation& e) { return pattern(e.q.closure.sigma); },
                             "'+' or '-' (exact), None without force closure.")
      .def_property_readonly("signs",
                             [](const Evaluation& e) {
                               py::list l;
                               for (auto s : e.q.closure.signs) l.append(sign_char(s));
                               return l;
                             },
                             "The exact signs of (-1)^i D_i, '+', '-' or '0'.")
      .def_property_readonly("det",
                             [](const Evaluation& e) {
                               py::list l;
                               for (const auto& d : e.q.det) l.append(fraction(d));
                               return l;
                             },
                             "det'_i for the four facets (exact Fractions).")
      .def_property_readonly("fingers",
                             [](const Evaluation& e) {
                               py::list l;
                               for (const auto& f : e.q.fingers) l.append(py::make_tuple(f.edge, fraction(f.s)));
                               return l;
                             },
                             "The fingers as (edge, s) with s an exact Fraction.")
      .def_property_readonly("points",
                             [](const Evaluation& e) {
                               py::list l;
                               for (const auto& p : e.q.points) l.append(point(p));
                               return l;
                             },
                             "The finger points (exact).")
      .def_property_readonly("wrenches",
                             [](const Evaluation& e) {
                               py::array_t<double> a({py::ssize_t(4), py::ssize_t(3)});
                               auto v = a.mutable_unchecked<2>();
                               for (int j = 0; j < 4; ++j)
                                 for (int c = 0; c < 3; ++c) v(j, c) = e.q.wrenches[j][c];
                               return a;
                             },
                             "The unit wrenches (n_x, n_y, torque) as a (4, 3) float64 array (floats).")
      .def_property_readonly("mw", [](const Evaluation& e) { return e.q.mw_double(); }, "M_w (float; 0 without closure).")
      .def_property_readonly("mf", [](const Evaluation& e) { return e.q.mf_double(); }, "M_f (float; 0 without closure).")
      .def_property_readonly("mw_enclosure", [](const Evaluation& e) { return enclosure(e.q.mw); },
                             "M_w as an enclosure (lo, hi).")
      .def_property_readonly("mf_enclosure", [](const Evaluation& e) { return enclosure(e.q.mf); },
                             "M_f as an enclosure (lo, hi).")
      .def_property_readonly("mw_squared_exact",
                             [](const Evaluation& e) { return opt_fraction(e.q.exact && e.q.closure.force_closure, e.q.mw_sq); },
                             "M_w^2 as an exact Fraction (rational-normal polygons, force closure), else None.")
      .def_property_readonly("mf_exact",
                             [](const Evaluation& e) { return opt_fraction(e.q.exact && e.q.closure.force_closure, e.q.mf_exact); },
                             "M_f as an exact Fraction (rational-normal polygons, force closure), else None.")
      .def("to_dict", [](const Evaluation& e) { return json_to_py(grasp::eval_json(*e.P, e.q)); },
           "The same dictionary as `grasp eval --json` (exact numbers as 'p/q' strings).")
      .def("__repr__", [](const Evaluation& e) {
        return std::string("<grasp.Evaluation force_closure=") + (e.q.closure.force_closure ? "True" : "False") +
               " mw=" + std::to_string(e.q.mw_double()) + " mf=" + std::to_string(e.q.mf_double()) + ">";
      });

  m.def(
      "_eval",
      [](const PolygonPtr& P, py::sequence fingers, unsigned long precision) {
        if (py::len(fingers) != 4)
          throw InputError(ErrorCode::BadFinger,
                           "exactly four fingers are needed, got " + std::to_string(py::len(fingers)));
        if (precision < 32 || precision > 65536) throw InputError(ErrorCode::BadOption, "precision must lie in 32..65536");
        grasp::Grasp g;
        for (std::size_t j = 0; j < 4; ++j) g[j] = to_finger(*P, fingers[j], j);
        return Evaluation{P, grasp::evaluate_grasp(*P, g, precision)};
      },
      py::arg("polygon"), py::arg("fingers"), py::arg("precision"));

  // ---- eval with friction (issue 12, MATH.md §9) ----
  py::class_<FrictionEvaluation>(m, "FrictionEvaluation", R"doc(
The quality of one frictional grasp of 2..6 Coulomb point contacts (Polygon.eval with
friction=MU), as `grasp eval --friction MU --json`: exact force closure, eps_mu (float,
enclosure, exact square on rational-normal polygons) and the minimal friction mu*.)doc")
      .def_property_readonly("mu", [](const FrictionEvaluation& e) { return fraction(e.q.mu); },
                             "The friction coefficient used (exact Fraction).")
      .def_property_readonly("force_closure", [](const FrictionEvaluation& e) { return e.q.force_closure; },
                             "Exact force-closure verdict at mu.")
      .def_property_readonly("eps", [](const FrictionEvaluation& e) { return e.q.eps_double(); },
                             "eps_mu, the distance from the origin to the wrench hull's boundary (float; 0 "
                             "without force closure).")
      .def_property_readonly("eps_enclosure", [](const FrictionEvaluation& e) { return enclosure(e.q.eps); },
                             "eps_mu as an enclosure (lo, hi) of floats rounded outward.")
      .def_property_readonly("eps_squared_exact",
                             [](const FrictionEvaluation& e) -> py::object {
                               if (!e.q.force_closure) return fraction(Rational(0));
                               return opt_fraction(e.q.exact, e.q.eps_sq);
                             },
                             "eps_mu^2 as an exact Fraction (0 without force closure; with force closure on "
                             "rational-normal polygons only), else None.")
      .def_property_readonly("mu_star",
                             [](const FrictionEvaluation& e) {
                               return e.q.mu_star.infinite ? HUGE_VAL : e.q.mu_star.approx;
                             },
                             "mu*, the infimum of the friction coefficients giving force closure (float; math.inf "
                             "when none does).")
      .def_property_readonly("mu_star_exact",
                             [](const FrictionEvaluation& e) {
                               const auto& m = e.q.mu_star;
                               return opt_fraction(!m.infinite && m.is_rational, m.value);
                             },
                             "mu* as an exact Fraction when it is rational, else None (see mu_star_polynomial).")
      .def_property_readonly("mu_star_polynomial",
                             [](const FrictionEvaluation& e) -> py::object {
                               const auto& m = e.q.mu_star;
                               if (m.infinite || m.is_rational) return py::none();
                               py::list c;
                               for (const auto& z : m.polynomial) c.append(py_int(z));
                               return py::make_tuple(c, py::make_tuple(fraction(m.lo), fraction(m.hi)));
                             },
                             "Irrational mu*: (coefficients, (lo, hi)), the integer coefficients highest degree "
                             "first of an irreducible polynomial whose unique root in (lo, hi) is mu* (exact); "
                             "else None.")
      .def_property_readonly("mu_star_attained", [](const FrictionEvaluation& e) { return e.q.mu_star.attained; },
                             "True only when the grasp is force closure already at mu = 0 (exact).")
      .def_property_readonly("mu_star_infinite", [](const FrictionEvaluation& e) { return e.q.mu_star.infinite; },
                             "True when no friction coefficient gives force closure (exact).")
      .def_property_readonly("fingers",
                             [](const FrictionEvaluation& e) {
                               py::list l;
                               for (const auto& f : e.q.fingers) l.append(py::make_tuple(f.edge, fraction(f.s)));
                               return l;
                             },
                             "The contacts as (edge, s) with s an exact Fraction.")
      .def_property_readonly("points",
                             [](const FrictionEvaluation& e) {
                               py::list l;
                               for (const auto& p : e.q.points) l.append(point(p));
                               return l;
                             },
                             "The contact points (exact).")
      .def_property_readonly("wrenches",
                             [](const FrictionEvaluation& e) {
                               py::array_t<double> a({py::ssize_t(e.q.wrenches.size()), py::ssize_t(3)});
                               auto v = a.mutable_unchecked<2>();
                               for (std::size_t i = 0; i < e.q.wrenches.size(); ++i)
                                 for (int c = 0; c < 3; ++c) v(i, c) = e.q.wrenches[i][c];
                               return a;
                             },
                             "The primitive wrenches (f_x, f_y, torque / rho) as a (2k, 3) float64 array (k "
                             "when mu = 0; floats). Wrench 2j is n + mu t of contact j, 2j + 1 is n - mu t.")
      .def_property_readonly("facets",
                             [](const FrictionEvaluation& e) {
                               py::list l;
                               for (const auto& f : e.q.facets) {
                                 py::dict d;
                                 d["wrenches"] = f.wrenches;
                                 d["distance"] = f.distance.mid();
                                 d["distance_enclosure"] = enclosure(f.distance);
                                 d["distance_squared_exact"] = opt_fraction(f.exact, f.distance_sq);
                                 l.append(d);
                               }
                               return l;
                             },
                             "The wrench hull's facets (with force closure): the primitive wrenches on each "
                             "(exact), its distance (float), enclosure, and exact squared distance or None.")
      .def_property_readonly("precision", [](const FrictionEvaluation& e) { return e.q.precision; },
                             "MPFR bits of the enclosures.")
      .def("to_dict", [](const FrictionEvaluation& e) { return json_to_py(grasp::friction_json(*e.P, e.q)); },
           "The same dictionary as `grasp eval --friction MU --json` (exact numbers as 'p/q' strings).")
      .def("__repr__", [](const FrictionEvaluation& e) {
        return std::string("<grasp.FrictionEvaluation mu=") + grasp::to_string(e.q.mu) +
               " force_closure=" + (e.q.force_closure ? "True" : "False") + " eps=" + std::to_string(e.q.eps_double()) +
               " mu_star=" + (e.q.mu_star.infinite ? std::string("inf") : std::to_string(e.q.mu_star.approx)) + ">";
      });

  m.def(
      "_eval_friction",
      [](const PolygonPtr& P, py::sequence fingers, py::object mu_obj, unsigned long precision) {
        // The same checks, order and error codes as `grasp eval --friction` (src/cli/cmd_eval.cpp).
        if (precision < 32 || precision > 65536) throw InputError(ErrorCode::BadOption, "precision must lie in 32..65536");
        const Rational mu = to_rational(mu_obj, "friction coefficient");
        if (grasp::sign(mu) < 0)
          throw InputError(ErrorCode::BadOption, "friction must be >= 0, got " + grasp::to_string(mu));
        const std::size_t k = py::len(fingers);
        if (k < grasp::kMinFrictionFingers || k > grasp::kMaxFrictionFingers)
          throw InputError(ErrorCode::BadFinger, "friction needs 2..6 fingers, got " + std::to_string(k));
        std::vector<grasp::Finger> fs;
        for (std::size_t j = 0; j < k; ++j) fs.push_back(to_finger(*P, fingers[j], j));
        return FrictionEvaluation{
            P, interruptible([&] { return grasp::evaluate_friction(*P, fs, mu, precision); }, nullptr)};
      },
      py::arg("polygon"), py::arg("fingers"), py::arg("mu"), py::arg("precision"));

  // ---- optimize ----
  py::class_<Result>(m, "OptimizeResult", R"doc(
An optimal grasp (Polygon.optimize). Attribute names are the keys of `grasp optimize
--json`; exact numbers are Fractions, enclosures (lo, hi) floats, floats float.)doc")
      .def_property_readonly("metric", [](const Result& x) { return grasp::metric_name(x.r.metric); }, "'w' or 'f'.")
      .def_property_readonly("method", [](const Result& x) { return x.r.method; }, "The method used.")
      .def_property_readonly("found", [](const Result& x) { return x.r.found; },
                             "False only when no force-closure grasp exists.")
      .def_property_readonly("quality", [](const Result& x) { return x.r.value; }, "The optimum (float).")
      .def_property_readonly("quality_enclosure",
                             [](const Result& x) {
                               return enclosure(x.r.metric == grasp::Metric::W ? x.r.quality.mw : x.r.quality.mf);
                             },
                             "The optimal grasp's quality as an enclosure (lo, hi).")
      .def_property_readonly("quality_exact",
                             [](const Result& x) {
                               const auto& q = x.r.quality;
                               const bool w = x.r.metric == grasp::Metric::W;
                               return opt_fraction(q.exact && x.r.found, w ? q.mw_sq : q.mf_exact);
                             },
                             "Exact Fraction for these rational fingers: M_w^2 (metric w) or M_f (metric f); None "
                             "when the polygon is not rational-normal.")
      .def_property_readonly("other_metric",
                             [](const Result& x) {
                               return x.r.metric == grasp::Metric::W ? x.r.quality.mf_double() : x.r.quality.mw_double();
                             },
                             "The same grasp's quality under the other metric (float).")
      .def_property_readonly("fingers",
                             [](const Result& x) {
                               py::list l;
                               for (const auto& f : x.r.fingers) l.append(py::make_tuple(f.edge, fraction(f.s)));
                               return l;
                             },
                             "The fingers as (edge, s), s an exact Fraction.")
      .def_property_readonly("points",
                             [](const Result& x) {
                               py::list l;
                               for (const auto& p : x.r.quality.points) l.append(point(p));
                               return l;
                             },
                             "The finger points (exact).")
      .def_property_readonly("assignment", [](const Result& x) { return x.r.assignment.edges; },
                             "The fingers' edges in canonical order.")
      .def_property_readonly("sign_pattern", [](const Result& x) { return pattern(x.r.sign_pattern); }, "'+', '-' or None.")
      .def_property_readonly("type", [](const Result& x) { return x.r.type ? py::object(py::int_(x.r.type)) : py::object(py::none()); },
                             "M_w: the paper's type 1-4; None otherwise.")
      .def_property_readonly("active_facets", [](const Result& x) { return x.r.active_facets; },
                             "Facets whose value equals the optimum.")
      .def_property_readonly("fingers_at_vertices", [](const Result& x) { return x.r.fingers_at_vertices; },
                             "Fingers with s = 0 or s = 1.")
      .def_property_readonly("seconds", [](const Result& x) { return x.r.seconds; }, "Run time (float).")
      .def_property_readonly("notes", [](const Result& x) { return x.r.notes; }, "Remarks of the optimizer (str).")
      .def_property_readonly("certificate_written", [](const Result& x) { return x.r.certificate.written; },
                             "True when a certificate was written (optimize(certificate=PATH)).")
      .def_property_readonly("certificate_epsilon",
                             [](const Result& x) { return opt_fraction(x.r.certificate.written, x.r.cert_epsilon); },
                             "The certificate's epsilon (exact), None without a certificate.")
      .def_property_readonly("evaluation", [](const Result& x) { return Evaluation{x.P, x.r.quality}; },
                             "The optimal grasp evaluated by the kernel (an Evaluation).")
      .def("to_dict", &Result::to_dict, "The same dictionary as `grasp optimize --json`.")
      .def("__repr__", [](const Result& x) {
        return std::string("<grasp.OptimizeResult M_") + grasp::metric_name(x.r.metric) + " = " +
               std::to_string(x.r.value) + ", method " + x.r.method + ">";
      });
  m.def("_optimize", &optimize, "Polygon.optimize's core (use that).", py::arg("polygon"), py::arg("metric"), py::arg("method"), py::arg("certificate"),
        py::arg("threads"), py::arg("gap"), py::arg("resolution"), py::arg("precision"), py::arg("exact"),
        py::arg("rel_accuracy"));

  // ---- frictional optima (issue 12) ----
  py::class_<FrictionOptimum>(m, "FrictionOptimum", R"doc(
The eps_mu-optimal K-finger frictional grasp (Polygon.optimize with friction=MU).
Attribute names are the keys of `grasp optimize --friction MU --json`; exact numbers are
Fractions, enclosures (lo, hi) floats, floats float. The search is in floats; the grasp
is evaluated exactly; with certificate=PATH the optimum's interval [certificate_lo,
certificate_k) is proved in a file that grasp.certify checks.)doc")
      .def_property_readonly("mu", [](const FrictionOptimum& x) { return fraction(x.o.mu); }, "The friction coefficient (exact).")
      .def_property_readonly("fingers_count", [](const FrictionOptimum& x) { return x.o.fingers; }, "K.")
      .def_property_readonly("found", [](const FrictionOptimum& x) { return x.r.found; },
                             "False only when no force-closure grasp exists (mu = 0 with fewer than 4 fingers).")
      .def_property_readonly("quality", [](const FrictionOptimum& x) { return x.r.found ? x.r.quality.eps_double() : 0.0; },
                             "eps_mu of the reported grasp (float).")
      .def_property_readonly("quality_enclosure", [](const FrictionOptimum& x) { return enclosure(x.r.quality.eps); },
                             "Its enclosure (lo, hi).")
      .def_property_readonly("eps_squared_exact",
                             [](const FrictionOptimum& x) { return opt_fraction(x.r.found && x.r.quality.exact, x.r.quality.eps_sq); },
                             "eps_mu^2 exactly on rational-normal polygons, else None.")
      .def_property_readonly("fingers",
                             [](const FrictionOptimum& x) {
                               py::list l;
                               for (const auto& f : x.r.fingers) l.append(py::make_tuple(f.edge, fraction(f.s)));
                               return l;
                             },
                             "[(edge, s)] with s exact.")
      .def_property_readonly("search_upper_bound", [](const FrictionOptimum& x) { return x.r.upper_bound; },
                             "The search's float upper bound on the optimum (not certified).")
      .def_property_readonly("certified", [](const FrictionOptimum& x) { return x.r.certificate.written; },
                             "True when a certificate was written (certificate=PATH).")
      .def_property_readonly("certificate_lo", [](const FrictionOptimum& x) { return opt_fraction(x.r.certificate.written, x.r.certificate.lo); },
                             "The certified lower end of the optimum (exact), None without a certificate.")
      .def_property_readonly("certificate_k", [](const FrictionOptimum& x) { return opt_fraction(x.r.certificate.written, x.r.certificate.k); },
                             "The certified strict upper bound k of the optimum (exact), None without a certificate.")
      .def_property_readonly("evaluation", [](const FrictionOptimum& x) { return FrictionEvaluation{x.P, x.r.quality}; },
                             "The grasp evaluated by the kernel (a FrictionEvaluation, with mu*).")
      .def_property_readonly("seconds", [](const FrictionOptimum& x) { return x.r.seconds; }, "Run time (float).")
      .def_property_readonly("notes", [](const FrictionOptimum& x) { return x.r.notes; }, "Remarks of the optimizer (str).")
      .def("to_dict", [](const FrictionOptimum& x) { return json_to_py(grasp::friction_optimum_json(*x.P, x.o, x.r)); },
           "The same dictionary as `grasp optimize --friction MU --json`.")
      .def("__repr__", [](const FrictionOptimum& x) {
        return "<grasp.FrictionOptimum mu=" + grasp::to_string(x.o.mu) + " K=" + std::to_string(x.o.fingers) +
               " eps=" + std::to_string(x.r.found ? x.r.quality.eps_double() : 0.0) +
               (x.r.certificate.written ? " certified>" : ">");
      });
  m.def("_optimize_friction", &optimize_friction, "Polygon.optimize(friction=...)'s core (use that).",
        py::arg("polygon"), py::arg("mu"), py::arg("fingers"), py::arg("certificate"), py::arg("threads"),
        py::arg("precision"));

  // ---- certify ----
  m.def(
      "_certify",
      [](py::object path, py::object text, int threads) {
        const unsigned t = threads_arg(threads);
        try {
          grasp::certify::Result r;
          if (!path.is_none()) {
            const std::string p = fspath(path);
            r = interruptible([&] { return grasp::certify::certify_file(p, t); }, nullptr);
          } else {
            const std::string s = text.cast<std::string>();
            r = interruptible([&] { return grasp::certify::certify_text(s, t); }, nullptr);
          }
          return certify_result(r);
        } catch (const InputError& e) {
          raise_input_error(g_certificate_error, e);
          throw py::error_already_set();
        }
      },
      py::arg("path"), py::arg("text"), py::arg("threads"));

  // ---- the M_f cell complex ----
  py::class_<Complex>(m, "MfComplex", "The M_f cell complex C of one assignment and sign pattern (Polygon.mf_complex).")
      .def_property_readonly("assignment", [](const Complex& c) { return c.X.A.edges; }, "The four edges, sorted.")
      .def_property_readonly("pattern", [](const Complex& c) { return pattern(c.X.sigma); }, "The sign pattern, '+' or '-'.")
      .def_property_readonly("exact", [](const Complex& c) { return c.X.exact; },
                             "True on rational-normal polygons; else the walls are exact for edge lengths rounded "
                             "within 2^-50 (docs/MF.md).")
      .def_property_readonly("empty", [](const Complex& c) { return c.X.P_empty; },
                             "True when the force-closure polytope P is empty.")
      .def_property_readonly("cells",
                             [](const Complex& c) {
                               py::list l;
                               for (const auto& C : c.X.cells) {
                                 py::dict d;
                                 d["labels"] = C.label;
                                 py::list q;
                                 for (const auto& x : C.interior) q.append(fraction(x));
                                 d["interior_point"] = py::tuple(q);
                                 d["interior_depth"] = fraction(C.depth);
                                 d["vertices"] = C.vertices;
                                 d["neighbours"] = C.neighbours;
                                 l.append(d);
                               }
                               return l;
                             },
                             "Per cell: labels, an exact interior point (Fractions), its depth, vertex ids, neighbours.")
      .def_property_readonly("vertices",
                             [](const Complex& c) {
                               py::list l;
                               for (const auto& v : c.X.vertices) {
                                 py::list q;
                                 for (const auto& x : v) q.append(fraction(x));
                                 l.append(py::tuple(q));
                               }
                               return l;
                             },
                             "The complex's vertices in s-space (exact 4-tuples of Fractions).")
      .def_property_readonly("f_vector", [](const Complex& c) { return c.X.f; },
                             "Faces of dimension 0..3, then the number of cells.")
      .def_property_readonly("euler_characteristic", [](const Complex& c) { return c.X.euler; },
                             "f0 - f1 + f2 - f3 + cells (1 for a non-empty complex).")
      .def_property_readonly("lps", [](const Complex& c) { return c.X.lps; }, "LPs solved.")
      .def("to_dict", [](const Complex& c) { return json_to_py(grasp::complex::complex_json(*c.P, c.X, c.faces)); },
           "The same dictionary as `grasp mf-complex --json` (with --no-faces when faces=False).")
      .def("__repr__", [](const Complex& c) {
        return "<grasp.MfComplex with " + std::to_string(c.X.cells.size()) + " cells>";
      });
  m.def(
      "_mf_complex",
      [](const PolygonPtr& P, std::vector<long> edges, const std::string& pat, bool faces) {
        if (edges.size() != 4) throw InputError(ErrorCode::BadOption, "edges needs exactly four edge indices");
        std::sort(edges.begin(), edges.end());
        for (long e : edges)
          if (e < 0 || std::size_t(e) >= P->size())
            throw InputError(ErrorCode::BadOption, "edges: edge " + std::to_string(e) + " does not exist (0.." +
                                                       std::to_string(P->size() - 1) + ")");
        if (edges[0] == edges[2] || edges[1] == edges[3])
          throw InputError(ErrorCode::BadOption, "edges: an edge may carry at most two fingers");
        if (pat != "+" && pat != "-") throw InputError(ErrorCode::BadOption, "pattern must be + or -");
        grasp::Assignment A;
        for (int j = 0; j < 4; ++j) A.edges[j] = std::size_t(edges[j]);
        grasp::complex::ComplexOptions o;
        o.faces = faces;
        return interruptible(
            [&] {
              const grasp::complex::MfPolygon M = grasp::complex::make_mf_polygon(*P);
              return Complex{P, grasp::complex::build_complex(M, A, pat == "+" ? 1 : -1, o), faces};
            },
            nullptr);
      },
      py::arg("polygon"), py::arg("edges"), py::arg("pattern"), py::arg("faces"));

  // ---- generate ----
  m.def(
      "_generate",
      [](int lines, int count, std::uint64_t seed, const std::string& directions, int min_vertices, int max_vertices,
         long box, py::object outdir) {
        grasp::GenerateOptions o;
        o.lines = lines;
        o.count = count;
        o.seed = seed;
        if (directions != "pythagorean" && directions != "general")
          throw InputError(ErrorCode::BadOption, "directions must be 'pythagorean' or 'general'");
        o.directions = directions == "general" ? grasp::LineDirections::General : grasp::LineDirections::Pythagorean;
        o.min_vertices = min_vertices;
        o.max_vertices = max_vertices;
        o.box = box;
        const grasp::GenerateResult r = interruptible([&] { return grasp::generate_polygons(o); }, nullptr);
        py::list out;
        std::string dir = outdir.is_none() ? std::string() : fspath(outdir);
        for (std::size_t k = 0; k < r.polygons.size(); ++k) {
          if (!dir.empty())
            grasp::write_file_atomic(dir + "/" + grasp::generated_polygon_name(k),
                                     grasp::generated_polygon_text(o, r.polygons[k], k));
          out.append(std::make_shared<grasp::Polygon>(grasp::Polygon::from_vertices(r.polygons[k].vertices)));
        }
        return out;
      },
      py::arg("lines"), py::arg("count"), py::arg("seed"), py::arg("directions"), py::arg("min_vertices"),
      py::arg("max_vertices"), py::arg("box"), py::arg("outdir"));

  // ---- experiment (grasp.batch.experiment) ----
  m.def(
      "_run_experiment",
      [](const std::string& dataset, std::vector<int> resolutions, int shard_index, int shard_count, int threads) {
        grasp::ExperimentOptions o;
        o.dataset = dataset;
        o.resolutions = std::move(resolutions);
        o.shard_index = shard_index;
        o.shard_count = shard_count;
        if (shard_count < 1 || shard_index < 0 || shard_index >= shard_count)
          throw InputError(ErrorCode::BadOption, "shard must be i/N with 0 <= i < N");
        o.threads = threads_arg(threads);
        return interruptible([&] { return grasp::run_experiment(o).dump(); }, nullptr);
      },
      py::arg("dataset"), py::arg("resolutions"), py::arg("shard_index"), py::arg("shard_count"), py::arg("threads"));
  m.def(
      "_merge_experiments",
      [](const std::vector<std::string>& docs) {
        std::vector<nlohmann::ordered_json> d;
        for (const auto& s : docs) d.push_back(nlohmann::ordered_json::parse(s));
        return grasp::merge_experiments(d).dump();
      },
      py::arg("docs"));
  m.def(
      "_write_experiment",
      [](const std::string& doc, const std::string& outdir) {
        return grasp::write_experiment(nlohmann::ordered_json::parse(doc), outdir);
      },
      py::arg("doc"), py::arg("outdir"));
  m.def(
      "_without_timings",
      [](const std::string& doc) { return grasp::without_timings(nlohmann::ordered_json::parse(doc)).dump(); },
      py::arg("doc"));
  m.def(
      "_dataset_files", [](const std::string& dir) { return grasp::dataset_files(dir); }, py::arg("dir"));
}
