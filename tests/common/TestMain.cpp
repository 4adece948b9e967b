// GoogleTest main for grainbridge tests: MPI (through Tpetra) is initialised around the tests.
// Rank 0 prints the GoogleTest report; every other rank prints only its failures, each line
// prefixed with its rank, so that a check that fails on rank 1 alone says what failed (the
// process's exit code alone fails the test, through mpiexec).
#include <gtest/gtest.h>

#include <iostream>
#include <sstream>
#include <string>

#include <Tpetra_Core.hpp>

namespace {

/// Prints the failed assertions of this rank, "[rank r] file:line: Failure" and the message.
class FailurePrinter : public ::testing::EmptyTestEventListener {
 public:
  explicit FailurePrinter(int rank) : rank_(rank) {}

  // The test's name is kept from OnTestStart: UnitTest::current_test_info() takes the lock that
  // GoogleTest holds while it reports a part result, so calling it here would deadlock.
  void OnTestStart(const ::testing::TestInfo& test) override {
    test_ = std::string(test.test_suite_name()) + "." + test.name();
  }

  void OnTestPartResult(const ::testing::TestPartResult& result) override {
    if (!result.failed()) return;
    std::ostringstream os;
    os << "[rank " << rank_ << "] " << test_ << " " << (result.file_name() ? result.file_name() : "unknown file") << ":"
       << result.line_number() << ": Failure\n";
    std::istringstream lines(result.message());
    for (std::string line; std::getline(lines, line);) os << "[rank " << rank_ << "] " << line << "\n";
    std::cout << os.str() << std::flush;
  }

 private:
  int rank_;
  std::string test_;
};

}  // namespace

int main(int argc, char** argv) {
  Tpetra::ScopeGuard mpi(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  const int rank = Tpetra::getDefaultComm()->getRank();
  if (rank != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
    listeners.Append(new FailurePrinter(rank));
  }
  return RUN_ALL_TESTS();
}
