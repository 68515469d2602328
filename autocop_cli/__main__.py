from autocop_cli.cli import main

main()
