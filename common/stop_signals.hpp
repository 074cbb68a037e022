#pragma once
/// How a long-running program learns it should stop: SIGINT and SIGTERM call one handler
/// (which should only set a flag the main loop polls), SIGPIPE is ignored so that a peer that
/// closed its socket or pipe is an error return from write, not the end of the process.

namespace orchard::common {

/// Installs `handler` for SIGINT and SIGTERM (sigaction, no SA_RESTART: a blocking call returns
/// EINTR so the loop sees the flag) and ignores SIGPIPE.
void install_stop_signals(void (*handler)(int));

}  // namespace orchard::common
