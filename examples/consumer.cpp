// consumer.cpp - libwheelset from C++17, found through pkg-config.
//
//   c++ -std=c++17 consumer.cpp $(pkg-config --cflags --libs wheelset)
//
// A thin header-only layer a C++ code would write once: every error code
// becomes a ws::error exception carrying wheelset_strerror's text, states
// are std::array, and the RK45 stepper owns its workspace (RAII; copyable,
// since the library's stepping state is plain doubles).  Prints the linear
// and exact hunting of demo.c's wheelset, integrates one exact period with
// the stepper and shows how close the orbit closes, then shows the exception
// of a non-physical geometry.  Exit status 0 on success.
#include <wheelset.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace ws {

struct error : std::runtime_error {
    int code;
    error(int c, const char *what)
        : std::runtime_error(std::string(what) + ": " + wheelset_strerror(c)), code(c) {}
};

inline void check(int rc, const char *what)
{
    if (rc != WHEELSET_OK) throw error(rc, what);
}

using state = std::array<double, 2>;  // (psi, theta) [rad]

class model {
public:
    explicit model(const wheelset_geometry &g)
    {
        check(wheelset_model_from_geometry(&g, &m_), "wheelset_model_from_geometry");
    }
    const wheelset_model *get() const { return &m_; }
    double omega() const { double w; check(wheelset_omega(&m_, &w), "wheelset_omega"); return w; }
    double period(double A) const { double T; check(wheelset_period(&m_, A, &T), "wheelset_period"); return T; }
    double max_amplitude() const
    {
        double A; check(wheelset_max_amplitude(&m_, &A), "wheelset_max_amplitude"); return A;
    }
    state field_X(const state &y) const
    {
        state dy; check(wheelset_field_X(&m_, y[0], y[1], dy.data()), "wheelset_field_X"); return dy;
    }
private:
    wheelset_model m_;
};

// Dormand-Prince 5(4) on the field X, stepping interface; the stepping
// state lives in the vector (wheelset_rk45_work_len(2) doubles).
class rk45_X {
public:
    rk45_X(const model &m, double t0, const state &y0, double t_end, double tol)
        : m_(m), work_(wheelset_rk45_work_len(2))
    {
        wheelset_rk45_opts o = WHEELSET_RK45_OPTS_INIT;
        o.rtol = o.atol = tol;
        check(wheelset_rk45_init(wheelset_rhs_X, user(), 2, t0, y0.data(), t_end, &o,
                                 work_.data(), work_.size()), "wheelset_rk45_init");
    }
    // one accepted step; returns the new time
    double step(state &y)
    {
        double t;
        check(wheelset_rk45_step(wheelset_rhs_X, user(), work_.data(), &t, y.data()), "wheelset_rk45_step");
        return t;
    }
    wheelset_rk45_stats stats() const
    {
        wheelset_rk45_stats s = WHEELSET_RK45_STATS_INIT;
        check(wheelset_rk45_get(work_.data(), nullptr, nullptr, &s), "wheelset_rk45_get");
        return s;
    }
private:
    void *user() { return const_cast<wheelset_model *>(m_.get()); }  // read only by wheelset_rhs_X
    model m_;
    std::vector<double> work_;
};

}  // namespace ws

int main()
{
    try {
        const wheelset_geometry g = { 0.46, std::atan(1.0 / 40.0), 0.3, 0.75, 30.0 };
        const ws::model m(g);
        const double A = 0.01, T = m.period(A);
        std::printf("omega %.10f rad/s, A_max %.9f mrad\n", m.omega(), 1e3 * m.max_amplitude());
        const ws::state x = m.field_X({ A, 0.0 });
        std::printf("T(10 mrad) %.10f s, theta' at (A, 0) %.10e 1/s (psi' %s 0)\n", T, x[1],
                    x[0] == 0.0 ? "=" : "!=");

        ws::state y = { A, 0.0 };
        ws::rk45_X rk(m, 0.0, y, T, 1e-10);
        double t = 0.0;
        while (t < T) t = rk.step(y);
        const bool closed = std::fabs(y[0] - A) < 1e-9 && std::fabs(y[1]) < 1e-9;
        std::printf("after one period T(A) (rk45, tol 1e-10, %s): back at (A, 0) to 1e-9: %s\n",
                    rk.stats().naccept > 0 ? "stepped" : "no step", closed ? "yes" : "no");
        if (!closed) return 1;

        try {
            const wheelset_geometry flat = { 0.46, 0.0, 0.3, 0.75, 30.0 };  // alpha = 0: no cone
            ws::model bad(flat);
            return 1;
        } catch (const ws::error &e) {
            std::printf("caught ws::error %d: %s\n", e.code, e.what());
        }
    } catch (const std::exception &e) {
        std::fprintf(stderr, "consumer: %s\n", e.what());
        return 1;
    }
    return 0;
}
