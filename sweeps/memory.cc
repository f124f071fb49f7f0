#include <ringtire/sweep/memory.h>

#include <stdexcept>

namespace ringtire::sweeps {

std::size_t ResultDataset::column(const std::string& label) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == label) return i;
  }
  throw std::out_of_range("sweep dataset '" + name + "' has no entry '" + label + "'");
}

std::size_t SweepResult::axis_index(const std::string& param) const {
  for (std::size_t i = 0; i < axes.size(); ++i) {
    if (axes[i] == param) return i;
  }
  throw std::out_of_range("sweep has no axis '" + param + "'");
}

const ResultDataset& SweepResult::dataset(const std::string& name) const {
  for (const auto& d : datasets) {
    if (d.name == name) return d;
  }
  throw std::out_of_range("sweep has no dataset '" + name + "'");
}

SweepResult run_in_memory(const SweepSpec& spec, int threads) {
  const Plan plan(spec, Shard{}, "in-memory");
  const auto& qs = plan.quantities();
  SweepResult r;
  r.points = plan.design().size();
  r.frequencies_rad_s = spec.frequencies_rad_s;
  for (const auto& a : spec.axes) r.axes.push_back(a.param);
  r.axis_values.resize(r.points * r.axes.size());
  for (std::size_t p = 0; p < r.points; ++p) {
    plan.design().axis_values(p, std::span<double>(r.axis_values.data() + p * r.axes.size(),
                                                   r.axes.size()));
  }

  // The datasets of each quantity: one, or one per part (entry e belongs to part e % parts).
  std::vector<std::size_t> first(qs.size());
  for (std::size_t q = 0; q < qs.size(); ++q) {
    const Quantity& Q = *qs[q];
    first[q] = r.datasets.size();
    const std::size_t parts = Q.datasets();
    for (std::size_t k = 0; k < parts; ++k) {
      ResultDataset d;
      d.name = Q.parts.empty() ? Q.name : Q.parts[k].name;
      d.unit = Q.parts.empty() ? Q.unit : Q.parts[k].unit;
      d.description = Q.parts.empty() ? Q.description : Q.parts[k].description;
      d.is_complex = Q.is_complex;
      d.on_frequency_grid = Q.on_frequency_grid;
      d.columns = Q.columns;
      d.coordinates = Q.coordinates;
      d.roots = Q.roots;
      d.entries = Q.size() / parts;
      d.values.resize(r.points * d.entries * (Q.is_complex ? 2 : 1));
      d.status.resize(r.points);
      d.notes.resize(r.points);
      r.datasets.push_back(std::move(d));
    }
  }

  ChunkEvaluator eval(plan, threads);
  ChunkData chunk;
  for (std::size_t c = 0; c < plan.total_chunks(); ++c) {
    eval.compute(c, chunk);
    for (std::size_t q = 0; q < qs.size(); ++q) {
      const Quantity& Q = *qs[q];
      const std::size_t parts = Q.datasets();
      const std::size_t width = Q.is_complex ? 2 : 1;
      for (std::size_t p = 0; p < chunk.points; ++p) {
        const std::size_t point = chunk.point_begin + p;
        const double* src = chunk.values[q].data() + p * Q.stored_size();
        for (std::size_t e = 0; e < Q.size(); ++e) {
          ResultDataset& d = r.datasets[first[q] + e % parts];
          double* dst = d.values.data() + (point * d.entries + e / parts) * width;
          for (std::size_t w = 0; w < width; ++w) dst[w] = src[e * width + w];
        }
        for (std::size_t k = 0; k < parts; ++k) {
          r.datasets[first[q] + k].status[point] = chunk.status[q][p];
          r.datasets[first[q] + k].notes[point] = chunk.notes[q][p];
        }
      }
    }
  }
  return r;
}

}  // namespace ringtire::sweeps
