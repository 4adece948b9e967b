#include "grainbridge/core/RankZero.hpp"

#include <string>

#include <Teuchos_CommHelpers.hpp>

#include "grainbridge/core/Errors.hpp"

namespace grainbridge {

namespace {
enum Outcome : int { kDone = 0, kInputError = 1, kRunError = 2 };
}  // namespace

void onRankZero(const Teuchos::Comm<int>& comm, const std::function<void()>& action) {
  int outcome = kDone;
  std::string message;
  if (comm.getRank() == 0) {
    try {
      action();
    } catch (const InputError& e) {
      outcome = kInputError;
      message = e.what();
    } catch (const std::exception& e) {
      outcome = kRunError;
      message = e.what();
    } catch (...) {
      outcome = kRunError;
      message = "unknown error on rank 0";
    }
  }
  Teuchos::broadcast<int, int>(comm, 0, Teuchos::outArg(outcome));
  if (outcome == kDone) return;
  int length = static_cast<int>(message.size());
  Teuchos::broadcast<int, int>(comm, 0, Teuchos::outArg(length));
  message.resize(static_cast<size_t>(length));
  if (length > 0) Teuchos::broadcast<int, char>(comm, 0, length, message.data());
  if (outcome == kInputError) throw InputError(message);
  throw RunError(message);
}

}  // namespace grainbridge
