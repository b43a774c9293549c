#include "controllers/tts/learning/train_options.h"

namespace tts::learning {

TrainOptions TrainOptionsFromConfig(const config::ConfigNode& node) {
  node.RequireOnlyKeys(
      {"epochs", "batch_size", "learning_rate", "weight_decay", "seed", "threads", "checkpoint_every", "log_every"});
  TrainOptions o;
  o.epochs = node.Get("epochs", o.epochs);
  o.batch_size = node.Get("batch_size", o.batch_size);
  o.learning_rate = node.Get("learning_rate", o.learning_rate);
  o.weight_decay = node.Get("weight_decay", o.weight_decay);
  o.seed = static_cast<uint64_t>(node.Get("seed", static_cast<int>(o.seed)));
  o.threads = node.Get("threads", o.threads);
  o.checkpoint_every = node.Get("checkpoint_every", o.checkpoint_every);
  o.log_every = node.Get("log_every", o.log_every);
  if (o.epochs < 1) node["epochs"].Fail("an integer >= 1");
  if (o.batch_size < 1) node["batch_size"].Fail("an integer >= 1");
  if (!(o.learning_rate > 0)) node["learning_rate"].Fail("a number > 0");
  if (o.weight_decay < 0) node["weight_decay"].Fail("a number >= 0");
  if (o.threads < 1) node["threads"].Fail("an integer >= 1");
  if (o.log_every < 1) node["log_every"].Fail("an integer >= 1");
  if (o.checkpoint_every < 1 || o.checkpoint_every % o.log_every != 0) {
    node["checkpoint_every"].Fail("a positive multiple of log_every (" + std::to_string(o.log_every) + ")");
  }
  return o;
}

}  // namespace tts::learning
