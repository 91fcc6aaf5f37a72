// Clean stops on SIGINT/SIGTERM: while a StopSignal is alive, the first signal only raises a
// flag that the run loop polls; a second one of the same kind kills the program as usual.
#pragma once

namespace graintwin::app {

class StopSignal {
 public:
  StopSignal();   // installs the handlers
  ~StopSignal();  // restores the previous ones
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;

  bool requested() const;
  // The signal received ("SIGINT", "SIGTERM"), or "" if none.
  const char* name() const;
};

}  // namespace graintwin::app
