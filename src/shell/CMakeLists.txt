# What the tools need from the operating system and the terminal: result files written whole,
# checked writes to standard output, terminal-safe text, the shell completion scripts and the
# wording of usage errors.
mdesc_add_module(shell SOURCES completion.cpp fd_stream.cpp output_file.cpp safe_text.cpp usage.cpp
  DEPS mdesc::diag mdesc::source fmt::fmt)
