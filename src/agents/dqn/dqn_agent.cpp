// DDQN, TDQN and BDQN on LibTorch: the only source file that includes LibTorch's headers (they
// take about 20 s to compile), so the networks and the whole algorithm read top to bottom here.

#include "hdrl/agents/dqn/dqn_agent.hpp"

#include <ATen/CPUGeneratorImpl.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <malloc.h>
#include <torch/optim/adam.h>
#include <torch/serialize/input-archive.h>
#include <torch/serialize/output-archive.h>
#include <torch/utils.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <variant>

#include "double_dqn_target.hpp"
#include "gradient_clipping.hpp"
#include "hdrl/agents/agent_support.hpp"
#include "hdrl/error.hpp"
#include "hdrl/replay/observation_rows.hpp"
#include "one_hot_layer.hpp"

namespace hdrl {
namespace {

// The Huber loss is quadratic within 1 of the target and linear beyond (Mnih et al. 2015's
// error clipping), as in the reference baselines.
constexpr double kHuberDelta = 1.0;

// LibTorch frees and re-allocates the same few hundred kilobytes of activations and gradients
// at every update. By default glibc gives freed memory at the top of its heap back to the
// system and faults it in again, zeroed, at the next update: page faults and page clearing
// took about half of TDQN's time on CartPole-long (71 against 165 steps/s measured with and
// without). Keeping freed memory in the process, as PyTorch users get from jemalloc or
// tcmalloc, makes the baseline what a competent user runs. Process-wide, so set once.
void keep_freed_memory_in_process() {
  static const bool done = [] {
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    mallopt(M_TOP_PAD, 64 << 20);
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    return true;
  }();
  static_cast<void>(done);
}

// A minibatch's one-hot rows as one_hot_layer takes them.
struct OneHotRows {
  torch::Tensor columns;  // [B] int64, -1 where the row is all +0
  torch::Tensor values;   // [B] float
};

// A minibatch's observations as the first layer takes them: a dense [B, n], or one-hot rows.
using LayerInput = std::variant<torch::Tensor, OneHotRows>;

// k MLPs of one shape, each layer's weights stacked as [k, in, out] so that one batched matrix
// product (baddbmm) runs that layer of all k networks at once: no loop over the networks.
class StackedMlp {
 public:
  // sizes: n, hidden..., m. Initialised as torch.nn.Linear is: every weight and bias of a layer
  // with `in` inputs ~ U(-1/sqrt(in), 1/sqrt(in)).
  StackedMlp(int members, const std::vector<std::int64_t>& sizes, at::Generator& generator,
             bool trainable) {
    for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
      const double bound = 1.0 / std::sqrt(static_cast<double>(sizes[l]));
      weights_.push_back(torch::empty({members, sizes[l], sizes[l + 1]})
                             .uniform_(-bound, bound, generator)
                             .requires_grad_(trainable));
      biases_.push_back(torch::empty({members, 1, sizes[l + 1]})
                            .uniform_(-bound, bound, generator)
                            .requires_grad_(trainable));
      activations_.push_back(torch::empty({1, sizes[l + 1]}));
    }
  }

  // All k networks on the same B rows: Q-values [k, B, m].
  torch::Tensor forward(const LayerInput& x) const {
    torch::Tensor h = std::visit([this](const auto& rows) { return first_layer(rows); }, x);
    for (std::size_t l = 1; l < weights_.size(); ++l) {
      h.relu_();
      h = torch::baddbmm(biases_[l], h, weights_[l]);
    }
    return h;
  }

  // Network `member` alone on one observation x [1, n]: Q-values [1, m], written into activation
  // buffers kept from step to step (acting runs every step and needs no gradient).
  const torch::Tensor& forward_member(int member, const torch::Tensor& x) {
    const torch::Tensor* h = &x;
    for (std::size_t l = 0; l < weights_.size(); ++l) {
      torch::addmm_out(activations_[l], biases_[l][member], *h, weights_[l][member]);
      if (l + 1 < weights_.size()) activations_[l].relu_();
      h = &activations_[l];
    }
    return *h;
  }

  // The same networks, frozen: the target networks start as a copy of the online ones.
  StackedMlp frozen_copy() const {
    StackedMlp copy;
    for (std::size_t l = 0; l < weights_.size(); ++l) {
      copy.weights_.push_back(weights_[l].detach().clone());
      copy.biases_.push_back(biases_[l].detach().clone());
      copy.activations_.push_back(torch::empty_like(activations_[l]));
    }
    return copy;
  }

  void copy_from(const StackedMlp& other) {
    torch::NoGradGuard no_grad;
    for (std::size_t l = 0; l < weights_.size(); ++l) {
      weights_[l].copy_(other.weights_[l]);
      biases_[l].copy_(other.biases_[l]);
    }
  }

  std::vector<torch::Tensor> parameters() const {
    std::vector<torch::Tensor> all;
    for (std::size_t l = 0; l < weights_.size(); ++l) {
      all.push_back(weights_[l]);
      all.push_back(biases_[l]);
    }
    return all;
  }

  void write_to(torch::serialize::OutputArchive& archive, const std::string& name) const {
    const std::vector<torch::Tensor> all = parameters();
    for (std::size_t i = 0; i < all.size(); ++i)
      archive.write(fmt::format("{}.{}", name, i), all[i]);
  }

  // Overwrites the values in place, so that the optimizer keeps its hold on these tensors.
  void read_from(torch::serialize::InputArchive& archive, const std::string& name, ByteReader& in) {
    torch::NoGradGuard no_grad;
    const std::vector<torch::Tensor> all = parameters();
    for (std::size_t i = 0; i < all.size(); ++i) {
      const std::string key = fmt::format("{}.{}", name, i);
      torch::Tensor saved;
      archive.read(key, saved);
      if (saved.sizes() != all[i].sizes() || saved.scalar_type() != all[i].scalar_type()) {
        in.fail(fmt::format("network tensor {} has shape {} where {} is expected", key,
                            fmt::join(saved.sizes(), "x"), fmt::join(all[i].sizes(), "x")));
      }
      all[i].copy_(saved);
    }
  }

  // Network `member`'s layers, each weight transposed to outputs x inputs.
  DenseNetwork member_network(int member) const {
    torch::NoGradGuard no_grad;
    DenseNetwork layers;
    for (std::size_t l = 0; l < weights_.size(); ++l) {
      const torch::Tensor weight = weights_[l][member].t().contiguous();
      const torch::Tensor bias = biases_[l][member].contiguous();
      layers.push_back(
          {.inputs = static_cast<int>(weight.size(1)),
           .outputs = static_cast<int>(weight.size(0)),
           .weight = {weight.data_ptr<float>(), weight.data_ptr<float>() + weight.numel()},
           .bias = {bias.data_ptr<float>(), bias.data_ptr<float>() + bias.numel()}});
    }
    return layers;
  }

  std::vector<float> member_parameters(int member) const {
    std::vector<float> values;
    for (const auto& parameter : parameters()) {
      const torch::Tensor slice = parameter[member].contiguous();
      const float* data = slice.data_ptr<float>();
      values.insert(values.end(), data, data + slice.numel());
    }
    return values;
  }

 private:
  StackedMlp() = default;

  torch::Tensor first_layer(const torch::Tensor& x) const {
    return torch::baddbmm(biases_[0], x.expand({weights_[0].size(0), x.size(0), x.size(1)}),
                          weights_[0]);
  }
  torch::Tensor first_layer(const OneHotRows& x) const {
    return one_hot_layer(weights_[0], biases_[0], x.columns, x.values);
  }

  std::vector<torch::Tensor> weights_;      // layer l: [k, in_l, out_l]
  std::vector<torch::Tensor> biases_;       // layer l: [k, 1, out_l]
  std::vector<torch::Tensor> activations_;  // layer l: [1, out_l], forward_member's scratch
};

std::vector<std::int64_t> layer_sizes(const DqnConfig& config, int observation_size,
                                      int action_count) {
  std::vector<std::int64_t> sizes{observation_size};
  sizes.insert(sizes.end(), config.hidden_sizes.begin(), config.hidden_sizes.end());
  sizes.push_back(action_count);
  return sizes;
}

// A read-only array of the replay buffer as a tensor, without a copy.
torch::Tensor view_of(const float* data, at::IntArrayRef sizes) {
  return torch::from_blob(const_cast<float*>(data), sizes);
}

OneHotRows one_hot_rows_of_size(std::int64_t batch) {
  return {.columns = torch::empty({batch}, torch::kInt64), .values = torch::empty({batch})};
}

// Writes the rows' one-hot entries into `entries`; false if a row is not one-hot.
bool read_one_hot_rows(const RowMatrix& rows, OneHotRows& entries) {
  auto* columns = entries.columns.data_ptr<std::int64_t>();
  auto* values = entries.values.data_ptr<float>();
  for (Eigen::Index row = 0; row < rows.rows(); ++row) {
    const std::optional<OneHotEntry> entry =
        one_hot_entry({rows.row(row).data(), static_cast<std::size_t>(rows.cols())});
    if (!entry) return false;
    columns[row] = entry->column;
    values[row] = entry->value;
  }
  return true;
}

}  // namespace

at::Tensor one_hot_layer(const at::Tensor& weights, const at::Tensor& biases,
                         const at::Tensor& columns, const at::Tensor& values) {
  // A row of zeros gathers row 0 and scales it by its value, 0.
  const at::Tensor rows = weights.index_select(1, columns.clamp_min(0));
  return rows * values.view({1, -1, 1}) + biases;
}

at::Tensor double_dqn_targets(const at::Tensor& next_online_q, const at::Tensor& next_target_q,
                              const at::Tensor& rewards, const at::Tensor& discounts) {
  const at::Tensor best_action = next_online_q.argmax(2, /*keepdim=*/true);
  const at::Tensor next_value = next_target_q.gather(2, best_action).squeeze(2);
  return rewards + discounts * next_value;
}

void clip_gradient_norm_of_each_network(const std::vector<at::Tensor>& parameters,
                                        double max_norm) {
  torch::NoGradGuard no_grad;
  torch::Tensor squared_norms = torch::zeros({parameters.front().size(0)});
  for (const auto& parameter : parameters) {
    squared_norms.add_(parameter.grad().square().flatten(1).sum(1));
  }
  const torch::Tensor scale = (max_norm / (squared_norms.sqrt_() + 1e-6)).clamp_max_(1.0);
  for (const auto& parameter : parameters) {
    std::vector<std::int64_t> shape(static_cast<std::size_t>(parameter.dim()), 1);
    shape.front() = -1;
    parameter.grad().mul_(scale.view(shape));
  }
}

struct DqnAgent::Networks {
  Networks(const CommonConfig& config, const std::vector<std::int64_t>& sizes,
           at::Generator generator)
      : online(config.ensemble_size, sizes, generator, true),
        target(online.frozen_copy()),
        optimizer(online.parameters(), torch::optim::AdamOptions(config.learning_rate)),
        actions(torch::empty({config.batch_size}, torch::kInt64)),
        one_hot_states(one_hot_rows_of_size(config.batch_size)),
        one_hot_next_states(one_hot_rows_of_size(config.batch_size)) {
    // Osband et al. 2018: Q = f_theta + beta * p with p a fixed random network of the same shape.
    if (config.prior_scale > 0) prior.emplace(config.ensemble_size, sizes, generator, false);
  }

  StackedMlp online;
  StackedMlp target;
  std::optional<StackedMlp> prior;
  torch::optim::Adam optimizer;
  torch::Tensor actions;  // [B] int64: the minibatch's actions as gather indices
  OneHotRows one_hot_states;
  OneHotRows one_hot_next_states;
};

DqnAgent::DqnAgent(const Config& config, int observation_size, int action_count, std::uint64_t seed)
    : OffPolicyAgent(config, observation_size, action_count, seed, MaskDraw::per_transition,
                     TieBreak::lowest_action),
      max_grad_norm_(config.max_grad_norm) {
  // Process-wide: every algorithm is measured on config.threads cores (1 by default).
  torch::set_num_threads(config.threads);
  keep_freed_memory_in_process();
  // Weight initialisation draws from a LibTorch generator of its own, seeded from the run's seed,
  // so that two agents in one process do not share (or disturb) torch's global generator.
  at::Generator generator =
      at::detail::createCPUGenerator(Pcg64::for_stream(seed, kInitStream).next_u64());
  networks_ = std::make_unique<Networks>(
      common(), layer_sizes(config, observation_size, action_count), generator);
}

DqnAgent::~DqnAgent() = default;

void DqnAgent::member_q_values(int member, std::span<const float> observation, std::span<float> q) {
  torch::NoGradGuard no_grad;
  const torch::Tensor x = view_of(observation.data(), {1, observation_size()});
  const torch::Tensor& values = networks_->online.forward_member(member, x);
  if (networks_->prior) {
    values.add_(networks_->prior->forward_member(member, x), common().prior_scale);
  }
  std::copy_n(values.data_ptr<float>(), action_count(), q.begin());
}

void DqnAgent::sync_target() { networks_->target.copy_from(networks_->online); }

void DqnAgent::learn() {
  const CommonConfig& config = common();
  const std::int64_t batch = config.batch_size;
  const std::int64_t members = config.ensemble_size;
  Networks& nets = *networks_;
  sample_minibatch(minibatch_);
  // Only while the replay holds one-hot rows (DeepSea's) does the first layer gather them, so
  // that a task whose replay went dense keeps the dense product at every update (a Chain
  // minibatch can be all one-hot by chance: its first state's thermometer is).
  const bool one_hot = replay().observations_one_hot() &&
                       read_one_hot_rows(minibatch_.states, nets.one_hot_states) &&
                       read_one_hot_rows(minibatch_.next_states, nets.one_hot_next_states);
  const LayerInput states =
      one_hot ? LayerInput{nets.one_hot_states}
              : LayerInput{view_of(minibatch_.states.data(), {batch, observation_size()})};
  const LayerInput next_states =
      one_hot ? LayerInput{nets.one_hot_next_states}
              : LayerInput{view_of(minibatch_.next_states.data(), {batch, observation_size()})};
  const torch::Tensor rewards = view_of(minibatch_.rewards.data(), {batch});
  const torch::Tensor discounts = view_of(minibatch_.discounts.data(), {batch});
  std::copy(minibatch_.actions.begin(), minibatch_.actions.end(),
            nets.actions.data_ptr<std::int64_t>());
  const torch::Tensor taken_action = nets.actions.view({1, batch, 1}).expand({members, batch, 1});

  // TD targets from the networks as they are before this update, every network its own.
  torch::Tensor targets;
  {
    torch::NoGradGuard no_grad;
    torch::Tensor next_online = nets.online.forward(next_states);
    torch::Tensor next_target = nets.target.forward(next_states);
    if (nets.prior) {
      const torch::Tensor next_prior = nets.prior->forward(next_states).mul_(config.prior_scale);
      next_online.add_(next_prior);
      next_target.add_(next_prior);
    }
    targets = double_dqn_targets(next_online, next_target, rewards, discounts);
    // Q = f + beta * p with p fixed: the loss on f(s, a) + beta * p(s, a) - y is the loss on
    // f(s, a) - (y - beta * p(s, a)), so the prior moves to the target side, off the graph.
    if (nets.prior) {
      targets.sub_(nets.prior->forward(states).gather(2, taken_action).squeeze(2),
                   config.prior_scale);
    }
  }

  const torch::Tensor q_taken = nets.online.forward(states).gather(2, taken_action).squeeze(2);
  torch::Tensor losses = torch::huber_loss(q_taken, targets, at::Reduction::None, kHuberDelta);
  // Each network learns from its own share of the minibatch: a masked-out transition adds nothing
  // to that network's gradient. No parameter is shared, so the sum over networks keeps their
  // gradients apart; dividing by B makes each network's loss its batch mean.
  if (!replay().masks_all_ones()) {
    losses.mul_(view_of(minibatch_.masks.data(), {batch, members}).t());
  }
  const torch::Tensor loss = losses.sum().div_(static_cast<double>(batch));
  // Adam's step follows the schedule; its moment estimates are left as they are.
  static_cast<torch::optim::AdamOptions&>(nets.optimizer.param_groups().front().options())
      .lr(learning_rate());
  nets.optimizer.zero_grad();
  loss.backward();
  if (max_grad_norm_ > 0)
    clip_gradient_norm_of_each_network(nets.online.parameters(), max_grad_norm_);
  nets.optimizer.step();
}

std::vector<float> DqnAgent::member_parameters(int member) const {
  return networks_->online.member_parameters(member);
}

NetworkEnsemble DqnAgent::network_ensemble() const {
  NetworkEnsemble ensemble{
      .online = {}, .prior = {}, .prior_scale = static_cast<float>(common().prior_scale)};
  for (int member = 0; member < common().ensemble_size; ++member) {
    ensemble.online.push_back(networks_->online.member_network(member));
    if (networks_->prior) ensemble.prior.push_back(networks_->prior->member_network(member));
  }
  return ensemble;
}

void DqnAgent::save_model(ByteWriter& out) const {
  const Networks& nets = *networks_;
  torch::serialize::OutputArchive archive;
  nets.online.write_to(archive, "online");
  nets.target.write_to(archive, "target");
  if (nets.prior) nets.prior->write_to(archive, "prior");
  torch::serialize::OutputArchive optimizer;
  nets.optimizer.save(optimizer);
  archive.write("adam", optimizer);
  std::ostringstream bytes;
  archive.save_to(bytes);
  out.put_bool(nets.prior.has_value());
  out.put_string(bytes.str());
}

void DqnAgent::load_model(ByteReader& in) {
  Networks& nets = *networks_;
  if (in.get_bool("prior network flag") != nets.prior.has_value()) {
    in.fail(fmt::format("the networks were saved {} a prior network, and this agent has {}",
                        nets.prior ? "without" : "with", nets.prior ? "one" : "none"));
  }
  std::istringstream bytes(in.get_string("networks"));
  try {
    torch::serialize::InputArchive archive;
    archive.load_from(bytes);
    nets.online.read_from(archive, "online", in);
    nets.target.read_from(archive, "target", in);
    if (nets.prior) nets.prior->read_from(archive, "prior", in);
    torch::serialize::InputArchive optimizer;
    archive.read("adam", optimizer);
    nets.optimizer.load(optimizer);
  } catch (const c10::Error& error) {
    in.fail(fmt::format("the networks' LibTorch archive does not load: {}",
                        error.what_without_backtrace()));
  }
}

}  // namespace hdrl
