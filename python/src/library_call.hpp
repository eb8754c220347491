// How the Python module calls the library (docs/python.md, "Threads and Ctrl-C"): one call at a
// time, without the GIL, stoppable by Ctrl-C.
//
// The library is not thread-safe (CGAL is built without thread support), so calls are serialised
// by one lock: concurrent calls from Python threads are safe, and run one after the other. The
// call runs on a thread of its own while the calling thread, holding no lock Python needs, looks
// for signals every 50 ms; on Ctrl-C it sets the call's stop flag (VerifyOptions::stop), waits
// for the call to end (it ends `undecided` at its next look at the deadline) and raises
// KeyboardInterrupt. Python threads other than the main one never see signals: their calls run
// to the end.
#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

namespace cagecheck::python {

/// The lock that serialises library calls. Module-level state, the one piece of it: it guards a
/// library that is not thread-safe.
inline std::mutex& library_lock() {
  static std::mutex lock;
  return lock;
}

/// Runs `work(stop)` (stop: the flag to pass on as VerifyOptions::stop) as described above and
/// returns what it returns; rethrows what it throws; raises KeyboardInterrupt on Ctrl-C.
template <class Work>
auto library_call(Work&& work) -> decltype(work(static_cast<const std::atomic<bool>*>(nullptr))) {
  using Result = decltype(work(static_cast<const std::atomic<bool>*>(nullptr)));
  std::atomic<bool> stop{false};
  std::optional<Result> result;
  std::exception_ptr error;
  bool interrupted = false;
  {
    pybind11::gil_scoped_release release;
    std::lock_guard<std::mutex> serial(library_lock());
    std::mutex m;
    std::condition_variable cv;
    bool done = false;
    std::thread worker([&] {
      try {
        result.emplace(work(&stop));
      } catch (...) {
        error = std::current_exception();
      }
      std::lock_guard<std::mutex> g(m);
      done = true;
      cv.notify_one();
    });
    std::unique_lock<std::mutex> wait(m);
    while (!done) {
      if (cv.wait_for(wait, std::chrono::milliseconds(50), [&] { return done; })) break;
      wait.unlock();
      {
        pybind11::gil_scoped_acquire gil;
        if (!interrupted && PyErr_CheckSignals() != 0) {
          interrupted = true;  // KeyboardInterrupt (or the handler's exception) is now set
          stop = true;
        }
      }
      wait.lock();
    }
    wait.unlock();
    worker.join();
  }
  if (interrupted) throw pybind11::error_already_set();
  if (error) std::rethrow_exception(error);
  return std::move(*result);
}

}  // namespace cagecheck::python
