#include "tuning/rnn_backward.h"

#include <stdexcept>
#include <string>

namespace adsbtrack::rnn {
namespace {

using MatrixMap = Eigen::Map<Eigen::MatrixXd>;
using VectorMap = Eigen::Map<Eigen::VectorXd>;

// Views of the gradient vector, one per parameter block (column-major, as PackParameters).
struct GradientView {
  GradientView(const NetworkShape& shape, Eigen::VectorXd* g)
      : blocks(ParameterBlocks(shape)),
        lstm_w_x(At(g, 0)), lstm_w_h(At(g, 1)), lstm_b(AtVector(g, 2)),
        fc_w(At(g, 3)), fc_b(AtVector(g, 4)), prelu_slope(AtVector(g, 5)),
        head_w{At(g, 6), At(g, 8), At(g, 10)},
        head_b{AtVector(g, 7), AtVector(g, 9), AtVector(g, 11)} {}

  MatrixMap At(Eigen::VectorXd* g, size_t index) const {
    const ParameterBlock& b = blocks.at(index);
    return MatrixMap(g->data() + b.offset, b.rows, b.cols);
  }
  VectorMap AtVector(Eigen::VectorXd* g, size_t index) const {
    const ParameterBlock& b = blocks.at(index);
    return VectorMap(g->data() + b.offset, b.size());
  }

  std::vector<ParameterBlock> blocks;
  MatrixMap lstm_w_x, lstm_w_h;
  VectorMap lstm_b;
  MatrixMap fc_w;
  VectorMap fc_b, prelu_slope;
  MatrixMap head_w[kNumHeads];
  VectorMap head_b[kNumHeads];
};

const Eigen::MatrixXd& HeadWeights(const NetworkWeights& w, int head) {
  return head == 0 ? w.head_qcv_w : head == 1 ? w.head_qcj_w : w.head_r_w;
}

void CheckGradient(const NetworkWeights& weights, const Eigen::VectorXd* gradient) {
  if (gradient == nullptr || gradient->size() != ParameterCount(weights.shape)) {
    throw std::invalid_argument("rnn gradient: vector must have ParameterCount(shape) entries");
  }
}

}  // namespace

WindowCache ForwardWindow(const NetworkWeights& weights, const LstmState& initial_state,
                          const std::vector<Eigen::VectorXd>& inputs) {
  const NetworkShape& shape = weights.shape;
  if (inputs.empty()) throw std::invalid_argument("ForwardWindow: empty window");
  if (initial_state.h.size() != shape.hidden || initial_state.c.size() != shape.hidden) {
    throw std::invalid_argument("ForwardWindow: initial state must have hidden entries");
  }
  WindowCache cache;
  cache.initial_state = initial_state;
  cache.inputs = inputs;
  LstmState state = initial_state;
  LstmWorkspace workspace;
  for (const Eigen::VectorXd& x : inputs) {
    if (x.size() != shape.input_dim) {
      throw std::invalid_argument("ForwardWindow: input has " + std::to_string(x.size()) +
                                  " entries, input_dim is " + std::to_string(shape.input_dim));
    }
    StepInto(weights, x, &state, &workspace);
    cache.states.push_back(state);
    cache.gates.push_back(workspace.gates);
  }
  cache.u = Heads(weights, cache.states.back().h, &cache.heads);
  return cache;
}

void BackwardWindow(const NetworkWeights& weights, const WindowCache& cache,
                    const OutputVector<double>& dloss_du, Eigen::VectorXd* gradient) {
  CheckGradient(weights, gradient);
  const Eigen::Index hidden = weights.shape.hidden;
  GradientView g(weights.shape, gradient);

  // Heads: u = tanh(y).
  const OutputVector<double> dy =
      dloss_du.cwiseProduct((1.0 - cache.u.array().square()).matrix());
  const Eigen::VectorXd& p = cache.heads.prelu_p;
  const Eigen::VectorXd& z = cache.heads.fc_z;
  Eigen::VectorXd dp = Eigen::VectorXd::Zero(p.size());
  for (int head = 0; head < kNumHeads; ++head) {
    const Eigen::VectorXd dy_head = dy.segment(kHeadOffsets[head], kHeadSizes[head]);
    g.head_w[head].noalias() += dy_head * p.transpose();
    g.head_b[head] += dy_head;
    dp.noalias() += HeadWeights(weights, head).transpose() * dy_head;
  }

  // PReLU and FC.
  const Eigen::ArrayXd positive = (z.array() > 0.0).cast<double>();
  const Eigen::VectorXd dz =
      (dp.array() * (positive + (1.0 - positive) * weights.prelu_slope.array())).matrix();
  g.prelu_slope += (dp.array() * (1.0 - positive) * z.array()).matrix();
  const Eigen::VectorXd& h_last = cache.states.back().h;
  g.fc_w.noalias() += dz * h_last.transpose();
  g.fc_b += dz;
  Eigen::VectorXd dh = weights.fc_w.transpose() * dz;
  Eigen::VectorXd dc = Eigen::VectorXd::Zero(hidden);

  // LSTM, back through the window; the initial state is a constant. The gate gradients of
  // every step first, then the weight gradients in one pass over each matrix, each entry
  // getting the same additions in the same order (k = tau..1) as one outer product per step
  // would give it (bit-identical), with one pass over dW_h instead of tau.
  const size_t steps = cache.states.size();
  std::vector<Eigen::VectorXd> dgates(steps, Eigen::VectorXd(4 * hidden));
  for (size_t k = steps; k-- > 0;) {
    const LstmState& previous = k == 0 ? cache.initial_state : cache.states[k - 1];
    const Eigen::VectorXd& c = cache.states[k].c;
    const Eigen::VectorXd& gates = cache.gates[k];
    const auto i = gates.segment(0, hidden).array();
    const auto f = gates.segment(hidden, hidden).array();
    const auto gg = gates.segment(2 * hidden, hidden).array();
    const auto o = gates.segment(3 * hidden, hidden).array();
    const Eigen::ArrayXd t = c.array().tanh();
    const Eigen::ArrayXd d_o = dh.array() * t;
    dc.array() += dh.array() * o * (1.0 - t.square());
    Eigen::VectorXd& d = dgates[k];
    d.segment(0, hidden) = (dc.array() * gg * i * (1.0 - i)).matrix();
    d.segment(hidden, hidden) = (dc.array() * previous.c.array() * f * (1.0 - f)).matrix();
    d.segment(2 * hidden, hidden) = (dc.array() * i * (1.0 - gg.square())).matrix();
    d.segment(3 * hidden, hidden) = (d_o * o * (1.0 - o)).matrix();
    dc.array() *= f;
    if (k > 0) dh.noalias() = weights.lstm_w_h.transpose() * d;
  }
  const Eigen::Index inputs = weights.shape.input_dim;
  for (Eigen::Index j = 0; j < inputs; ++j) {
    auto column = g.lstm_w_x.col(j);
    for (size_t k = steps; k-- > 0;) column += cache.inputs[k](j) * dgates[k];
  }
  for (Eigen::Index j = 0; j < hidden; ++j) {
    auto column = g.lstm_w_h.col(j);
    for (size_t k = steps; k-- > 0;) {
      const LstmState& previous = k == 0 ? cache.initial_state : cache.states[k - 1];
      column += previous.h(j) * dgates[k];
    }
  }
  for (size_t k = steps; k-- > 0;) g.lstm_b += dgates[k];
}

double AddL1Regularisation(const NetworkWeights& weights, double lambda,
                           Eigen::VectorXd* gradient) {
  CheckGradient(weights, gradient);
  GradientView g(weights.shape, gradient);
  const Eigen::MatrixXd* const matrices[] = {&weights.lstm_w_x,   &weights.lstm_w_h,
                                             &weights.fc_w,       &weights.head_qcv_w,
                                             &weights.head_qcj_w, &weights.head_r_w};
  MatrixMap* const gradients[] = {&g.lstm_w_x,  &g.lstm_w_h,  &g.fc_w,
                                  &g.head_w[0], &g.head_w[1], &g.head_w[2]};
  double sum_abs = 0.0;
  for (size_t b = 0; b < 6; ++b) {
    sum_abs += matrices[b]->cwiseAbs().sum();
    gradients[b]->array() += lambda * matrices[b]->array().sign();
  }
  return lambda * sum_abs;
}

}  // namespace adsbtrack::rnn
