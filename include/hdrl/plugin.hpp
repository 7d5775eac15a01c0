#pragma once

// Code that needs a heavy library (LibTorch for the DQN agents, cairo for pictures, Open MPI) is
// built as a plugin that a program loads only when it is asked for, so that a run which never uses
// it does not map the library, hold its pages or pay for it at start-up. No path of the build tree
// is compiled in, so that the same binaries work installed.

#include <string_view>

namespace hdrl {

struct PluginName {
  std::string_view what;           // what it holds, for messages: "the DQN agents"
  std::string_view file_name;      // "libhdrl_dqn_plugin.so"
  std::string_view path_variable;  // an environment variable naming the file, which wins
};

// The address of `symbol` in the first plugin found: the file the path variable names; else
// beside the running program (the build tree's bin/), in the installed layout next to its bin/
// (a moved installation), or where the plugins were installed. Never unloaded: what it makes
// lives in its code. Throws hdrl::Error naming every place looked in and why each failed.
void* load_plugin_entry(const PluginName& plugin, const char* symbol);

}  // namespace hdrl
