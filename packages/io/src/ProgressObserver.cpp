#include "grainbridge/io/ProgressObserver.hpp"

#include <iomanip>
#include <ostream>
#include <sstream>

namespace grainbridge::io {

ProgressObserver::ProgressObserver(Teuchos::RCP<Piro::ObserverBase<double>> inner, double finalTime,
                                   std::ostream& os, bool terminal)
    : inner_(std::move(inner)),
      finalTime_(finalTime),
      os_(os),
      terminal_(terminal),
      start_(std::chrono::steady_clock::now()) {}

void ProgressObserver::observeState(const Thyra::VectorBase<double>& x,
                                    const Thyra::VectorBase<double>& xDot,
                                    const Thyra::VectorBase<double>& xDotDot, double t) {
  inner_->observeSolution(x, xDot, xDotDot, t);
  report(t);
}

void ProgressObserver::report(double t) {
  ++step_;
  const double fraction = finalTime_ > 0.0 ? t / finalTime_ : 0.0;
  if (!terminal_) {
    const int tenth = static_cast<int>(10.0 * fraction + 1e-9);
    if (tenth <= lastTenth_) return;
    lastTenth_ = tenth;
  }
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::ostringstream line;
  line << "  step " << step_ << "  t = " << std::setprecision(4) << t;
  if (fraction > 0.0 && fraction <= 1.0) {
    line << "  " << std::fixed << std::setprecision(0) << 100.0 * fraction << " %  "
         << std::setprecision(1) << elapsed << " s elapsed";
    if (fraction < 1.0) line << ", ~" << elapsed * (1.0 - fraction) / fraction << " s left";
  }
  if (terminal_) {
    os_ << '\r' << line.str() << "\x1b[K" << std::flush;
    lineOpen_ = true;
  } else {
    os_ << line.str() << '\n';
  }
}

void ProgressObserver::finish() {
  if (lineOpen_) os_ << '\n' << std::flush;
  lineOpen_ = false;
}

}  // namespace grainbridge::io
