#pragma once
// The form shared by eq. 17 (ankle2), eq. 25 (ankle1) and eq. 26 (torso):
// d(beta)/dt = k dc/dt, integrated per control step as beta += k (c - c_prev), starting
// from c = 0 and beta = 0. Integrated from there it equals k c: the derivative form differs
// from the proportional one only in its gain and in being smooth (thesis 3.3).
namespace walker {

class DerivativeReflex {
 public:
  explicit DerivativeReflex(double k) : k_(k) {}
  double step(double c) {
    beta_rad_ += k_ * (c - c_prev_);
    c_prev_ = c;
    return beta_rad_;
  }
  double beta_rad() const { return beta_rad_; }
  void reset() { c_prev_ = 0.0, beta_rad_ = 0.0; }

 private:
  double k_;
  double c_prev_ = 0.0;
  double beta_rad_ = 0.0;
};

}  // namespace walker
