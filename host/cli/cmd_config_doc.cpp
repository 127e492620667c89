// `dualeye config-doc` (hidden): docs/config.md's key tables from the key tables in the code; --update FILE
// rewrites the page's generated part in place.
#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include "host/cli/commands.hpp"
#include "host/io/config_doc.hpp"
#include "dualeye/errors.hpp"

namespace dualeye::cli {
namespace {

int run_config_doc(const std::string& update) {
  const std::string tables = config_key_tables();
  if (update.empty()) {
    std::fputs(tables.c_str(), stdout);
    return 0;
  }
  std::ifstream in(update);
  if (!in) throw InputError(update + ": cannot read");
  const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string updated = with_generated_part(page, update, tables);
  std::ofstream out(update);
  if (!(out << updated)) throw InputError(update + ": cannot write");
  return 0;
}

}  // namespace

Runner add_config_doc_command(CLI::App& app) {
  auto update = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("config-doc", "print docs/config.md's key tables");
  cmd->group("");  // a maintainer's tool, not in --help
  cmd->add_option("--update", *update, "rewrite the generated part of this markdown file");
  return [update] { return run_config_doc(*update); };
}

}  // namespace dualeye::cli
