from headneck_cli.cli import app

app(prog_name="headneck")
