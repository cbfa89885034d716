# The shipped models: name -> robot folder, scene family trained on, and checkpoint files in that folder.
# MnpPlanner.from_pretrained(name, checker) / MPNetPlanner.from_pretrained(name, checker) read this.
models: {}
