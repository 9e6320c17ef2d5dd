# The results schema: what a results folder holds (checks.json, summary.json, stages.csv and the
# other tables, the column dictionary, the trace header, the readings table) and how it is read
# and written. Below the engine and the verification layer: the report needs only this.
grainwave_module(NAME results LIBS grainwave::common nlohmann_json::nlohmann_json fmt::fmt)
