/* ----------------------------------------------------------------------
   POLYHEDRON package for LAMMPS: soft frictionless rigid convex polyhedra.
   jam_refit: the fits of a fix jam CSV file, made as fix jam makes them,
   for a run whose restart file is gone (where one is kept, "jam fix-ID fit"
   after read_restart is the way).

   usage: jam_refit FILE.csv FLOOR
   The states fitted: those of the last expansion (after the last
   consolidated state) that are not undone and in equilibrium (the CSV's
   own column), less a state halted below FLOOR (fix jam's floor), which
   fix jam before 2026-12-22 marked in equilibrium when ftol 1e10 left the
   paper's D_E alone to judge relaxations. Prints the fit lines of fix
   jam's JSON file and the number of expansion states left out, as one JSON
   object.
------------------------------------------------------------------------- */

#include "polyhedron_fit.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::vector<std::string> split(const std::string &line)
{
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();    // an empty last column (G)
  return fields;
}

[[noreturn]] void fail(const std::string &message)
{
  std::fprintf(stderr, "jam_refit: %s\n", message.c_str());
  std::exit(1);
}

struct Columns {
  std::map<std::string, std::size_t> index;
  std::size_t of(const std::string &name) const
  {
    const auto it = index.find(name);
    if (it == index.end()) fail("no column '" + name + "' in the CSV header (not a fix jam CSV file?)");
    return it->second;
  }
};

double number(const std::string &text, const std::string &path, int line)
{
  char *end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') fail(path + " line " + std::to_string(line) + ": '" + text + "' is not a number");
  return v;
}

}    // namespace

int main(int argc, char **argv)
{
  if (argc != 3) fail("usage: jam_refit FILE.csv FLOOR");
  const std::string path = argv[1];
  char *end = nullptr;
  const double floor = std::strtod(argv[2], &end);
  if (*argv[2] == '\0' || *end != '\0') fail(std::string("FLOOR '") + argv[2] + "' is not a number");
  std::ifstream in(path);
  if (!in) fail("cannot open " + path);
  std::string line;
  std::getline(in, line);
  Columns col;
  const auto header = split(line);
  for (std::size_t k = 0; k < header.size(); ++k) col.index[header[k]] = k;
  const std::size_t stage = col.of("stage"), phi = col.of("phi"), energy = col.of("energy"), depth = col.of("depth"),
                    z = col.of("Z"), backbone = col.of("Z_no_rattlers"), pressure = col.of("pressure"),
                    stop = col.of("stop"), equilibrium = col.of("equilibrium"), undone = col.of("undone");
  const bool has_g = col.index.count("G") > 0;

  std::vector<std::vector<std::string>> rows;
  std::vector<int> line_of;    // each row's line in the file, for the error messages
  std::size_t first = 0;    // the last expansion: the rows after the last consolidated state
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    rows.push_back(split(line));
    line_of.push_back(n);
    if (rows.back().size() != header.size())
      fail(path + " line " + std::to_string(n) + ": " + std::to_string(rows.back().size()) + " fields, the header has " +
           std::to_string(header.size()));
    if (rows.back()[stage] == "consolidate") first = rows.size();
  }
  std::vector<double> p, e, d, zs, zb, pr, g;
  int excluded = 0;    // as fix jam counts them: every expansion state not in equilibrium
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto &row = rows[k];
    if (row[stage] != "expand") continue;
    auto value = [&](std::size_t column) { return number(row[column], path, line_of[k]); };
    const bool halted_below_floor = row[stop] == "halt" && value(energy) < floor;
    const bool in_equilibrium = row[equilibrium] == "1" && !halted_below_floor;
    excluded += in_equilibrium ? 0 : 1;
    if (k < first || !in_equilibrium || row[undone] == "1") continue;
    p.push_back(value(phi));
    e.push_back(value(energy));
    d.push_back(value(depth));
    zs.push_back(value(z));
    zb.push_back(value(backbone));
    pr.push_back(value(pressure));
    g.push_back(has_g && !row[col.of("G")].empty() ? value(col.of("G")) : 0.0);
  }
  const auto f = PolyGeom::fit_jamming(p, e, d, zs, pr, g), fb = PolyGeom::fit_jamming(p, e, d, zb, pr, g);
  std::printf("{\n%s  \"states_out_of_equilibrium\": %d\n}\n", PolyGeom::jamming_fit_json(f, fb).c_str(), excluded);
  return 0;
}
