#include "homotopy/lane_group.h"

#include <exception>

#include <boost/context/fiber.hpp>
#include <boost/context/fixedsize_stack.hpp>

namespace sixbar::homotopy {

namespace context = boost::context;

struct LaneGroup::Fibers {
  context::fiber lane[kLanes];  // a suspended lane, to resume it
  context::fiber back[kLanes];  // the scheduler, as a lane suspended it
};

class LaneGroup::LaneSolver final : public LinearSolver {
 public:
  LaneSolver(LaneGroup& group, int lane) : group_(group), lane_(lane) {}
  bool factor(const std::complex<double>* a) override { return group_.factor(lane_, a); }
  void solve(std::complex<double>* b) const override { group_.solve(lane_, b); }

 private:
  LaneGroup& group_;
  int lane_;
};

LaneGroup::LaneGroup(int n) : lu_(n), rhs_(n), fibers_(std::make_unique<Fibers>()) {
  for (State& s : state_) s = State::finished;
}

LaneGroup::~LaneGroup() = default;

std::unique_ptr<LinearSolver> LaneGroup::solver(int lane) { return std::make_unique<LaneSolver>(*this, lane); }

void LaneGroup::suspend(int lane) { fibers_->back[lane] = std::move(fibers_->back[lane]).resume(); }

bool LaneGroup::factor(int lane, const std::complex<double>* a) {
  lu_.load(lane, a);
  state_[lane] = State::factoring;
  suspend(lane);
  return factored_[lane];
}

void LaneGroup::solve(int lane, std::complex<double>* b) {
  const int n = lu_.size();
  for (int i = 0; i < n; ++i) rhs_[i].set_lane(lane, b[i]);
  state_[lane] = State::solving;
  suspend(lane);
  for (int i = 0; i < n; ++i) b[i] = rhs_[i].lane(lane);
}

void LaneGroup::idle(int lane) {
  state_[lane] = State::idle;
  suspend(lane);
}

void LaneGroup::run(const std::function<void(int lane)>& body, const std::function<void()>& all_idle) {
  std::exception_ptr error;
  // The trackers' workspace is on the heap; a lane's stack holds the tracker's and the sink's frames.
  constexpr std::size_t kStack = 512 * 1024;
  for (int l = 0; l < kLanes; ++l) {
    state_[l] = State::running;
    fibers_->lane[l] = context::fiber(std::allocator_arg, context::fixedsize_stack(kStack),
                                      [this, l, &body, &error](context::fiber&& scheduler) {
                                        fibers_->back[l] = std::move(scheduler);
                                        try {
                                          body(l);
                                        } catch (const context::detail::forced_unwind&) {
                                          throw;  // the fiber is being destroyed: let it unwind
                                        } catch (...) {
                                          if (!error) error = std::current_exception();
                                        }
                                        state_[l] = State::finished;
                                        return std::move(fibers_->back[l]);
                                      });
  }
  for (;;) {
    // A round: every lane not waiting for a factorization runs until it waits for a solve or a
    // factorization, goes idle or returns.
    bool live = false;
    for (int l = 0; l < kLanes; ++l) {
      if (state_[l] == State::finished) continue;
      if (state_[l] != State::factoring) {
        state_[l] = State::running;
        fibers_->lane[l] = std::move(fibers_->lane[l]).resume();
      }
      live = live || state_[l] != State::finished;
    }
    if (!live) break;
    unsigned solving = 0, factoring = 0;
    for (int l = 0; l < kLanes; ++l) {
      if (state_[l] == State::solving) solving |= 1u << l;
      if (state_[l] == State::factoring) factoring |= 1u << l;
    }
    if (solving != 0) {
      lu_.solve(rhs_.data());
      for (int l = 0; l < kLanes; ++l)
        if (solving & (1u << l)) state_[l] = State::running;
    } else if (factoring != 0) {
      const unsigned ok = lu_.factor(factoring);
      for (int l = 0; l < kLanes; ++l) {
        factored_[l] = (ok >> l) & 1u;
        if (factoring & (1u << l)) state_[l] = State::running;
      }
    } else {
      all_idle();
    }
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace sixbar::homotopy
