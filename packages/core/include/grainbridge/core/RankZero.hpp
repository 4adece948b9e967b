#pragma once
/// \file RankZero.hpp
/// \brief Work that only rank 0 does (writing a file, creating a directory) with an outcome that
/// every rank shares, so that a failure on rank 0 never leaves the other ranks waiting in the
/// next collective call.

#include <functional>

#include <Teuchos_Comm.hpp>

namespace grainbridge {

/// \brief Runs \p action on rank 0 of \p comm only and makes its outcome collective.
///
/// If \p action returns, every rank returns. If it throws, every rank throws, with rank 0's
/// message: an InputError as InputError, anything else (RunError, std::filesystem errors, any
/// other exception) as RunError. Collective over \p comm: one broadcast, two more on failure;
/// \p action itself must not be collective (it runs on one rank).
void onRankZero(const Teuchos::Comm<int>& comm, const std::function<void()>& action);

}  // namespace grainbridge
