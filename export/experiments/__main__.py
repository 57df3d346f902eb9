from export.experiments.cli import main

main()
