// Whether the panel and the views show the current scene's v_s (its marker, its numbers and the
// click-to-isolines time) while a job runs: not while another model loads (they belong to the model
// being replaced), again when that load ends without a model (failed or cancelled: the old model
// stays, and its v_s is still true). GL-free.
#pragma once

namespace hcut::view {

class ModelLoad {
 public:
  void started() { loading_ = true; }
  void model_arrived() { loading_ = false; }
  void ended_without_model() { loading_ = false; }  // error, or the worker idle with no new model
  bool loading() const { return loading_; }
  bool show_current_source() const { return !loading_; }

 private:
  bool loading_ = false;
};

}  // namespace hcut::view
