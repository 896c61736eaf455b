#pragma once
// Dormand-Prince 8(5,3) with its 7th-order dense output (Hairer, Norsett & Wanner, "Solving ODEs
// I", 2nd ed., II.10 and Hairer's dop853.f; the same tableau as SciPy's
// scipy/integrate/_ivp/dop853_coefficients.py, from which the digits below are taken): the
// model's integrator since issue 18 (docs/integrator.md, "Work and precision", says why), with
// Dopri5 and Bs23 beside it for the work-precision study.
//
// Twelve stages a step, the thirteenth (f at the step's end) being the next step's first (FSAL):
// 12 new derivatives an accepted step against DOPRI5's 6, for an 8th-order step, so it pays once
// its steps are more than twice as long as DOPRI5's. The error estimate is Hairer's: the
// 5th-order estimate scaled by the 3rd-order one, err5^2 / sqrt(err5^2 + 0.01 err3^2), which
// behaves like an 8th-order estimate (h^8) and so allows the 1/8 exponent of the controller.
//
// The dense output needs three more derivatives (stages 14-16) a step. A step with no event and
// no output row inside needs none (in a run without history, every step but the events'), so
// they are formed only when asked for: prepare_dense(f) after step(), before dense(). The runner
// passes a derivative that does not touch the snapshot of the step's end
// (sim/src/simulation.cpp), and the stages count as evaluations when they are made.
//
// Otherwise the same interface as Dopri5, so the simulation's runner takes any of the three.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Core>

namespace tres::sim {

namespace dop853_tableau {
// Nodes (c), stage weights (a_ij, 1-based as in Hairer), the 8th-order weights (b), the 5th-order
// error weights (er), the weights bhh of the 3rd-order solution, the extra stages' nodes and
// weights, and the dense-output polynomials' weights (d4..d7). Zero entries are left out.
inline constexpr double c2 = 0.526001519587677318785587544488e-01;
inline constexpr double c3 = 0.789002279381515978178381316732e-01;
inline constexpr double c4 = 0.118350341907227396726757197510e+00;
inline constexpr double c5 = 0.281649658092772603273242802490e+00;
inline constexpr double c6 = 0.333333333333333333333333333333e+00;
inline constexpr double c7 = 0.25e+00;
inline constexpr double c8 = 0.307692307692307692307692307692e+00;
inline constexpr double c9 = 0.651282051282051282051282051282e+00;
inline constexpr double c10 = 0.6e+00;
inline constexpr double c11 = 0.857142857142857142857142857142e+00;
inline constexpr double c14 = 0.1e+00;
inline constexpr double c15 = 0.2e+00;
inline constexpr double c16 = 0.777777777777777777777777777778e+00;

inline constexpr double a21 = 5.26001519587677318785587544488e-2;
inline constexpr double a31 = 1.97250569845378994544595329183e-2;
inline constexpr double a32 = 5.91751709536136983633785987549e-2;
inline constexpr double a41 = 2.95875854768068491816892993775e-2;
inline constexpr double a43 = 8.87627564304205475450678981324e-2;
inline constexpr double a51 = 2.41365134159266685502369798665e-1;
inline constexpr double a53 = -8.84549479328286085344864962717e-1;
inline constexpr double a54 = 9.24834003261792003115737966543e-1;
inline constexpr double a61 = 3.7037037037037037037037037037e-2;
inline constexpr double a64 = 1.70828608729473871279604482173e-1;
inline constexpr double a65 = 1.25467687566822425016691814123e-1;
inline constexpr double a71 = 3.7109375e-2;
inline constexpr double a74 = 1.70252211019544039314978060272e-1;
inline constexpr double a75 = 6.02165389804559606850219397283e-2;
inline constexpr double a76 = -1.7578125e-2;
inline constexpr double a81 = 3.70920001185047927108779319836e-2;
inline constexpr double a84 = 1.70383925712239993810214054705e-1;
inline constexpr double a85 = 1.07262030446373284651809199168e-1;
inline constexpr double a86 = -1.53194377486244017527936158236e-2;
inline constexpr double a87 = 8.27378916381402288758473766002e-3;
inline constexpr double a91 = 6.24110958716075717114429577812e-1;
inline constexpr double a94 = -3.36089262944694129406857109825e0;
inline constexpr double a95 = -8.68219346841726006818189891453e-1;
inline constexpr double a96 = 2.75920996994467083049415600797e1;
inline constexpr double a97 = 2.01540675504778934086186788979e1;
inline constexpr double a98 = -4.34898841810699588477366255144e1;
inline constexpr double a101 = 4.77662536438264365890433908527e-1;
inline constexpr double a104 = -2.48811461997166764192642586468e0;
inline constexpr double a105 = -5.90290826836842996371446475743e-1;
inline constexpr double a106 = 2.12300514481811942347288949897e1;
inline constexpr double a107 = 1.52792336328824235832596922938e1;
inline constexpr double a108 = -3.32882109689848629194453265587e1;
inline constexpr double a109 = -2.03312017085086261358222928593e-2;
inline constexpr double a111 = -9.3714243008598732571704021658e-1;
inline constexpr double a114 = 5.18637242884406370830023853209e0;
inline constexpr double a115 = 1.09143734899672957818500254654e0;
inline constexpr double a116 = -8.14978701074692612513997267357e0;
inline constexpr double a117 = -1.85200656599969598641566180701e1;
inline constexpr double a118 = 2.27394870993505042818970056734e1;
inline constexpr double a119 = 2.49360555267965238987089396762e0;
inline constexpr double a1110 = -3.0467644718982195003823669022e0;
inline constexpr double a121 = 2.27331014751653820792359768449e0;
inline constexpr double a124 = -1.05344954667372501984066689879e1;
inline constexpr double a125 = -2.00087205822486249909675718444e0;
inline constexpr double a126 = -1.79589318631187989172765950534e1;
inline constexpr double a127 = 2.79488845294199600508499808837e1;
inline constexpr double a128 = -2.85899827713502369474065508674e0;
inline constexpr double a129 = -8.87285693353062954433549289258e0;
inline constexpr double a1210 = 1.23605671757943030647266201528e1;
inline constexpr double a1211 = 6.43392746015763530355970484046e-1;

inline constexpr double b1 = 5.42937341165687622380535766363e-2;
inline constexpr double b6 = 4.45031289275240888144113950566e0;
inline constexpr double b7 = 1.89151789931450038304281599044e0;
inline constexpr double b8 = -5.8012039600105847814672114227e0;
inline constexpr double b9 = 3.1116436695781989440891606237e-1;
inline constexpr double b10 = -1.52160949662516078556178806805e-1;
inline constexpr double b11 = 2.01365400804030348374776537501e-1;
inline constexpr double b12 = 4.47106157277725905176885569043e-2;

inline constexpr double bhh1 = 0.244094488188976377952755905512e+00;
inline constexpr double bhh2 = 0.733846688281611857341361741547e+00;
inline constexpr double bhh3 = 0.220588235294117647058823529412e-01;

inline constexpr double er1 = 0.1312004499419488073250102996e-01;
inline constexpr double er6 = -0.1225156446376204440720569753e+01;
inline constexpr double er7 = -0.4957589496572501915214079952e+00;
inline constexpr double er8 = 0.1664377182454986536961530415e+01;
inline constexpr double er9 = -0.3503288487499736816886487290e+00;
inline constexpr double er10 = 0.3341791187130174790297318841e+00;
inline constexpr double er11 = 0.8192320648511571246570742613e-01;
inline constexpr double er12 = -0.2235530786388629525884427845e-01;

inline constexpr double a141 = 5.61675022830479523392909219681e-2;
inline constexpr double a147 = 2.53500210216624811088794765333e-1;
inline constexpr double a148 = -2.46239037470802489917441475441e-1;
inline constexpr double a149 = -1.24191423263816360469010140626e-1;
inline constexpr double a1410 = 1.5329179827876569731206322685e-1;
inline constexpr double a1411 = 8.20105229563468988491666602057e-3;
inline constexpr double a1412 = 7.56789766054569976138603589584e-3;
inline constexpr double a1413 = -8.298e-3;
inline constexpr double a151 = 3.18346481635021405060768473261e-2;
inline constexpr double a156 = 2.83009096723667755288322961402e-2;
inline constexpr double a157 = 5.35419883074385676223797384372e-2;
inline constexpr double a158 = -5.49237485713909884646569340306e-2;
inline constexpr double a1511 = -1.08347328697249322858509316994e-4;
inline constexpr double a1512 = 3.82571090835658412954920192323e-4;
inline constexpr double a1513 = -3.40465008687404560802977114492e-4;
inline constexpr double a1514 = 1.41312443674632500278074618366e-1;
inline constexpr double a161 = -4.28896301583791923408573538692e-1;
inline constexpr double a166 = -4.69762141536116384314449447206e0;
inline constexpr double a167 = 7.68342119606259904184240953878e0;
inline constexpr double a168 = 4.06898981839711007970213554331e0;
inline constexpr double a169 = 3.56727187455281109270669543021e-1;
inline constexpr double a1613 = -1.39902416515901462129418009734e-3;
inline constexpr double a1614 = 2.9475147891527723389556272149e0;
inline constexpr double a1615 = -9.15095847217987001081870187138e0;

// d[r][j]: the weight of stage j+1 in the dense polynomial's coefficient r+4 (stages 1, 6-16; the
// columns of stages 2-5 are zero and left in so that the index is the stage's).
inline constexpr std::array<std::array<double, 16>, 4> d{{
    {-0.84289382761090128651353491142e+01, 0.0, 0.0, 0.0, 0.0, 0.56671495351937776962531783590e+00,
     -0.30689499459498916912797304727e+01, 0.23846676565120698287728149680e+01, 0.21170345824450282767155149946e+01,
     -0.87139158377797299206789907490e+00, 0.22404374302607882758541771650e+01, 0.63157877876946881815570249290e+00,
     -0.88990336451333310820698117400e-01, 0.18148505520854727256656404962e+02, -0.91946323924783554000451984436e+01,
     -0.44360363875948939664310572000e+01},
    {0.10427508642579134603413151009e+02, 0.0, 0.0, 0.0, 0.0, 0.24228349177525818288430175319e+03,
     0.16520045171727028198505394887e+03, -0.37454675472269020279518312152e+03, -0.22113666853125306036270938578e+02,
     0.77334326684722638389603898808e+01, -0.30674084731089398182061213626e+02, -0.93321305264302278729567221706e+01,
     0.15697238121770843886131091075e+02, -0.31139403219565177677282850411e+02, -0.93529243588444783865713862664e+01,
     0.35816841486394083752465898540e+02},
    {0.19985053242002433820987653617e+02, 0.0, 0.0, 0.0, 0.0, -0.38703730874935176555105901742e+03,
     -0.18917813819516756882830838328e+03, 0.52780815920542364900561016686e+03, -0.11573902539959630126141871134e+02,
     0.68812326946963000169666922661e+01, -0.10006050966910838403183860980e+01, 0.77771377980534432092869265740e+00,
     -0.27782057523535084065932004339e+01, -0.60196695231264120758267380846e+02, 0.84320405506677161018159903784e+02,
     0.11992291136182789328035130030e+02},
    {-0.25693933462703749003312586129e+02, 0.0, 0.0, 0.0, 0.0, -0.15418974869023643374053993627e+03,
     -0.23152937917604549567536039109e+03, 0.35763911791061412378285349910e+03, 0.93405324183624310003907691704e+02,
     -0.37458323136451633156875139351e+02, 0.10409964950896230045147246184e+03, 0.29840293426660503123344363579e+02,
     -0.43533456590011143754432175058e+02, 0.96324553959188282948394950600e+02, -0.39177261675615439165231486172e+02,
     -0.14972683625798562581422125276e+03},
}};
}  // namespace dop853_tableau

template <int N>
class Dop853 {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  struct Tolerance {
    double rtol = 1e-9;
    double atol = 1e-9;
  };

  // Zeros, not Eigen's uninitialised default: GCC's maybe-uninitialized (an error here) cannot
  // see that dense() reads the coefficients only after prepare_dense has written them.
  Dop853() {
    y0_.setZero();
    y1_.setZero();
    for (Vec& k : k_) k.setZero();
    for (Vec& r : r_) r.setZero();
  }

  /// One step of size h from (t, y) with k1 = f(t, y) given; returns the scaled error norm
  /// (accept when <= 1). Fills y1, and when the step is accepted also k7() = f(t+h, y1) (FSAL,
  /// named as Dopri5's): the error estimate does not use it, so a rejected step does not pay for
  /// it (as in Hairer's code). The dense output is not formed: prepare_dense(f) does that.
  template <class F>
  double step(F&& f, double t, const Vec& y, const Vec& k1, double h, const Tolerance& tol) {
    using namespace dop853_tableau;
    t0_ = t;
    h_ = h;
    y0_ = y;
    dense_ready_ = false;
    accepted_ = false;
    Vec* k = k_.data();  // k[j] is stage j+1
    k[0] = k1;
    f(t + c2 * h, Vec(y + h * (a21 * k[0])), k[1]);
    f(t + c3 * h, Vec(y + h * (a31 * k[0] + a32 * k[1])), k[2]);
    f(t + c4 * h, Vec(y + h * (a41 * k[0] + a43 * k[2])), k[3]);
    f(t + c5 * h, Vec(y + h * (a51 * k[0] + a53 * k[2] + a54 * k[3])), k[4]);
    f(t + c6 * h, Vec(y + h * (a61 * k[0] + a64 * k[3] + a65 * k[4])), k[5]);
    f(t + c7 * h, Vec(y + h * (a71 * k[0] + a74 * k[3] + a75 * k[4] + a76 * k[5])), k[6]);
    f(t + c8 * h, Vec(y + h * (a81 * k[0] + a84 * k[3] + a85 * k[4] + a86 * k[5] + a87 * k[6])), k[7]);
    f(t + c9 * h, Vec(y + h * (a91 * k[0] + a94 * k[3] + a95 * k[4] + a96 * k[5] + a97 * k[6] + a98 * k[7])), k[8]);
    f(t + c10 * h,
      Vec(y + h * (a101 * k[0] + a104 * k[3] + a105 * k[4] + a106 * k[5] + a107 * k[6] + a108 * k[7] + a109 * k[8])),
      k[9]);
    f(t + c11 * h,
      Vec(y + h * (a111 * k[0] + a114 * k[3] + a115 * k[4] + a116 * k[5] + a117 * k[6] + a118 * k[7] + a119 * k[8] +
                   a1110 * k[9])),
      k[10]);
    f(t + h,
      Vec(y + h * (a121 * k[0] + a124 * k[3] + a125 * k[4] + a126 * k[5] + a127 * k[6] + a128 * k[7] + a129 * k[8] +
                   a1210 * k[9] + a1211 * k[10])),
      k[11]);
    evaluations_ += 11;
    const Vec incr = b1 * k[0] + b6 * k[5] + b7 * k[6] + b8 * k[7] + b9 * k[8] + b10 * k[9] + b11 * k[10] + b12 * k[11];
    y1_ = y + h * incr;

    // Both estimates per unit h, scaled by atol + rtol max(|y0|, |y1|) (ERR and ERR2 of dop853.f).
    const Vec scale = (tol.atol + tol.rtol * y.cwiseAbs().cwiseMax(y1_.cwiseAbs()).array()).matrix();
    const Vec err3 = incr - bhh1 * k[0] - bhh2 * k[8] - bhh3 * k[11];
    const Vec err5 =
        er1 * k[0] + er6 * k[5] + er7 * k[6] + er8 * k[7] + er9 * k[8] + er10 * k[9] + er11 * k[10] + er12 * k[11];
    const double sq5 = err5.cwiseQuotient(scale).squaredNorm(), sq3 = err3.cwiseQuotient(scale).squaredNorm();
    double deno = sq5 + 0.01 * sq3;
    if (deno <= 0.0) deno = 1.0;
    const double norm = std::abs(h) * sq5 / std::sqrt(deno * N);
    if (!std::isfinite(norm)) return std::numeric_limits<double>::infinity();
    if (norm <= 1.0) {
      f(t + h, y1_, k[12]);
      evaluations_ += 1;
      accepted_ = true;
    }
    return norm;
  }

  /// Forms the dense output of the last step, which must have been accepted (it needs f at the
  /// end): stages 14-16, three evaluations of f, which must be the derivative the step used.
  /// Does nothing when already formed for this step.
  template <class F>
  void prepare_dense(F&& f) {
    if (dense_ready_) return;
    if (!accepted_) throw std::logic_error("Dop853::prepare_dense after a rejected step");
    using namespace dop853_tableau;
    const double t = t0_, h = h_;
    Vec* k = k_.data();
    f(t + c14 * h,
      Vec(y0_ + h * (a141 * k[0] + a147 * k[6] + a148 * k[7] + a149 * k[8] + a1410 * k[9] + a1411 * k[10] +
                     a1412 * k[11] + a1413 * k[12])),
      k[13]);
    f(t + c15 * h,
      Vec(y0_ + h * (a151 * k[0] + a156 * k[5] + a157 * k[6] + a158 * k[7] + a1511 * k[10] + a1512 * k[11] +
                     a1513 * k[12] + a1514 * k[13])),
      k[14]);
    f(t + c16 * h,
      Vec(y0_ + h * (a161 * k[0] + a166 * k[5] + a167 * k[6] + a168 * k[7] + a169 * k[8] + a1613 * k[12] +
                     a1614 * k[13] + a1615 * k[14])),
      k[15]);
    evaluations_ += 3;
    // The polynomial's coefficients (contd8 of dop853.f): the first three from the ends' values
    // and slopes, the last four from all 16 stages.
    const Vec dy = y1_ - y0_;
    r_[0] = dy;
    r_[1] = h * k[0] - dy;
    r_[2] = 2.0 * dy - h * (k[12] + k[0]);
    for (std::size_t i = 0; i < 4; ++i) {
      const auto& w = d[i];
      r_[3 + i] = h * (w[0] * k[0] + w[5] * k[5] + w[6] * k[6] + w[7] * k[7] + w[8] * k[8] + w[9] * k[9] +
                       w[10] * k[10] + w[11] * k[11] + w[12] * k[12] + w[13] * k[13] + w[14] * k[14] + w[15] * k[15]);
    }
    dense_ready_ = true;
  }

  /// The state at t within the last step (7th-order continuous extension). prepare_dense first.
  [[nodiscard]] Vec dense(double t) const {
    if (!dense_ready_) throw std::logic_error("Dop853::dense before prepare_dense");
    const double s = (t - t0_) / h_;
    const double s1 = 1.0 - s;
    return y0_ + s * (r_[0] + s1 * (r_[1] + s * (r_[2] + s1 * (r_[3] + s * (r_[4] + s1 * (r_[5] + s * r_[6]))))));
  }

  /// Step size for the next try after an error norm `err`: 0.9 err^(-1/8) within x1/3 ... x6
  /// (dop853.f's defaults).
  [[nodiscard]] static double next_h(double h, double err) {
    if (err == 0.0) return 6.0 * h;
    return h * std::clamp(0.9 * std::pow(err, -1.0 / 8.0), 1.0 / 3.0, 6.0);
  }

  /// After an accepted step: the same as next_h. dop853.f's default is no PI term (beta = 0),
  /// unlike DOPRI5's 0.04, so the previous step's norm is not used.
  [[nodiscard]] static double next_h_accepted(double h, double err, double /*err_prev*/) {
    return next_h(h, std::max(err, 1e-10));
  }

  [[nodiscard]] const Vec& y1() const noexcept { return y1_; }
  [[nodiscard]] const Vec& k7() const noexcept { return k_[12]; }  ///< f at the step's end (named as Dopri5's)
  [[nodiscard]] double t0() const noexcept { return t0_; }
  [[nodiscard]] double h() const noexcept { return h_; }
  [[nodiscard]] long evaluations() const noexcept { return evaluations_; }
  void count_evaluation(long n = 1) noexcept { evaluations_ += n; }

 private:
  double t0_ = 0.0, h_ = 0.0;
  Vec y0_, y1_;
  std::array<Vec, 16> k_;  // stages 1-12, f at the end (13), the dense output's 14-16
  std::array<Vec, 7> r_;   // the dense polynomial's coefficients
  bool dense_ready_ = false, accepted_ = false;
  long evaluations_ = 0;
};

}  // namespace tres::sim
