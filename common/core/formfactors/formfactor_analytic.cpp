#include "core/formfactors/formfactor_analytic.h"

#include "core/base/check.h"
#include "core/formfactors/lambert.h"

#include <algorithm>
#include <cmath>

namespace rad {

double formFactorB3(double a, double b, double c) {
    double A = a / c, B = b / c;
    double sa = std::sqrt(1 + A * A), sb = std::sqrt(1 + B * B);
    return (A / sa * std::atan(B / sa) + B / sb * std::atan(A / sb)) / (2 * pi);
}

double pointToParallelRectangle(double x0, double x1, double y0, double y1, double c) {
    // S(x, y): the signed B-3 factor of the rectangle between the axis and the corner (x, y).
    auto S = [c](double x, double y) {
        if (x == 0 || y == 0) return 0.0;
        double s = (x > 0) == (y > 0) ? 1.0 : -1.0;
        return s * formFactorB3(std::abs(x), std::abs(y), c);
    };
    return S(x1, y1) - S(x0, y1) - S(x1, y0) + S(x0, y0);
}

double formFactorC11(double a, double b, double c) {
    double X = a / c, Y = b / c;
    double sx = std::sqrt(1 + X * X), sy = std::sqrt(1 + Y * Y);
    return 2 / (pi * X * Y) *
           (std::log(std::sqrt((1 + X * X) * (1 + Y * Y) / (1 + X * X + Y * Y))) +
            X * sy * std::atan(X / sy) + Y * sx * std::atan(Y / sx) - X * std::atan(X) -
            Y * std::atan(Y));
}

double formFactorC14(double l, double w, double h) {
    double H = h / l, W = w / l, S = H * H + W * W;
    double logTerm = std::log((1 + W * W) * (1 + H * H) / (1 + S)) +
                     W * W * std::log(W * W * (1 + S) / ((1 + W * W) * S)) +
                     H * H * std::log(H * H * (1 + S) / ((1 + H * H) * S));
    return (W * std::atan(1 / W) + H * std::atan(1 / H) -
            std::sqrt(S) * std::atan(1 / std::sqrt(S)) + 0.25 * logTerm) /
           (pi * W);
}

double formFactorB12(double r, double h) {
    return r * r / (r * r + h * h);
}

double formFactorB13(double r, double h, double theta) {
    return std::cos(theta) * formFactorB12(r, h);
}

double pointToDiskOffAxis(double r, double h, double a) {
    double s = h * h + a * a + r * r;
    return 0.5 * (1 - (h * h + a * a - r * r) / std::sqrt(s * s - 4 * a * a * r * r));
}

double formFactorCoaxialDisks(double r1, double r2, double L) {
    double R1 = r1 / L, R2 = r2 / L;
    double S = 1 + (1 + R2 * R2) / (R1 * R1);
    return 0.5 * (S - std::sqrt(S * S - 4 * (r2 / r1) * (r2 / r1)));
}

namespace {
// P_n(x) by its three-term recurrence, and its derivative.
void legendre(int n, double x, double& p, double& dp) {
    double p0 = 1, p1 = x;
    for (int k = 2; k <= n; ++k) {
        double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
    }
    p = n == 0 ? 1 : p1;
    dp = n * (x * p1 - p0) / (x * x - 1);
}
} // namespace

void gaussLegendre(int n, std::vector<double>& nodes, std::vector<double>& weights) {
    RAD_CHECK(n >= 1, "Gauss-Legendre needs at least one node");
    nodes.assign(size_t(n), 0);
    weights.assign(size_t(n), 0);
    // The roots of P_n by Newton's method from cos(pi (i + 3/4) / (n + 1/2)).
    for (int i = 0; i < (n + 1) / 2; ++i) {
        double x = std::cos(pi * (i + 0.75) / (n + 0.5)), p = 0, dp = 0;
        for (int iter = 0; iter < 100; ++iter) {
            legendre(n, x, p, dp);
            double dx = p / dp;
            x -= dx;
            if (std::abs(dx) < 1e-16) break;
        }
        legendre(n, x, p, dp);
        nodes[size_t(i)] = -x;
        nodes[size_t(n - 1 - i)] = x;
        weights[size_t(i)] = weights[size_t(n - 1 - i)] = 2 / ((1 - x * x) * dp * dp);
    }
}

namespace {

// Integrates f over the map (s, t) in [0,1]^2 -> x(s, t) with area element jac(s, t) ds dt, on
// cells x cells sub-squares with order x order Gauss points each.
template <class Map, class Jac, class F>
double integrateSquare(const Map& at, const Jac& jac, const F& f, const QuadratureOptions& q) {
    std::vector<double> x, w;
    gaussLegendre(q.order, x, w);
    double h = 1.0 / q.cells, sum = 0;
    for (int ci = 0; ci < q.cells; ++ci)
        for (int cj = 0; cj < q.cells; ++cj)
            for (int a = 0; a < q.order; ++a)
                for (int b = 0; b < q.order; ++b) {
                    double s = (ci + 0.5 * (x[size_t(a)] + 1)) * h,
                           t = (cj + 0.5 * (x[size_t(b)] + 1)) * h;
                    sum += w[size_t(a)] * w[size_t(b)] * 0.25 * h * h * jac(s, t) * f(at(s, t));
                }
    return sum;
}

} // namespace

double areaToAreaUnoccluded(const Polygon& from, const Polygon& to, const QuadratureOptions& q) {
    const auto& v = from.vertices;
    auto kernel = [&](const point3& x) { return pointToPolygon(x, from.normal, to.vertices); };
    double integral = 0;
    if (v.size() == 4) {
        // A quad: the bilinear map of the unit square, its Jacobian |dx/ds x dx/dt|.
        auto at = [&](double s, double t) {
            return (1 - s) * (1 - t) * v[0] + s * (1 - t) * v[1] + s * t * v[2] +
                   (1 - s) * t * v[3];
        };
        auto jac = [&](double s, double t) {
            vec3 ds = (1 - t) * (v[1] - v[0]) + t * (v[2] - v[3]);
            vec3 dt = (1 - s) * (v[3] - v[0]) + s * (v[2] - v[1]);
            return glm::length(glm::cross(ds, dt));
        };
        integral = integrateSquare(at, jac, kernel, q);
    } else {
        // A fan of triangles, each the collapsed square x = a + s (b - a) + s t (c - b).
        for (size_t f = 1; f + 1 < v.size(); ++f) {
            const point3 &a = v[0], &b = v[f], &c = v[f + 1];
            double twiceArea = glm::length(glm::cross(b - a, c - a));
            auto at = [&](double s, double t) { return a + s * (b - a) + s * t * (c - b); };
            auto jac = [&](double s, double) { return twiceArea * s; };
            integral += integrateSquare(at, jac, kernel, q);
        }
    }
    return integral / from.area;
}

AnalyticRow::AnalyticRow(std::vector<Polygon> receivers) : receivers_(std::move(receivers)) {}

void AnalyticRow::computeRow(const Shooter& shooter, std::vector<double>& row) {
    row.assign(receivers_.size(), 0.0);
    std::vector<char> skip(receivers_.size(), 0);
    for (int j : shooter.skipReceivers)
        if (j >= 0 && size_t(j) < skip.size()) skip[size_t(j)] = 1;
    // Lambert's exact value from each sample point, weighted by its share of the patch.
    for (const SamplePoint& s : shooterPoints(shooter))
        for (size_t j = 0; j < receivers_.size(); ++j)
            if (!skip[j])
                row[j] += s.weight * pointToPolygon(s.position, shooter.polygon.normal,
                                                    receivers_[j].vertices);
}

} // namespace rad
