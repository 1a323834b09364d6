"""Command-line entry points, one per ``make`` target of the same name
(``python -m pam_experiments.cli.<name>``); they share libraries of the
package (cli_common, analysis, graph_run, offline), never each other."""
