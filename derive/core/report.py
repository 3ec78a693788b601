"""REPORT.md: the machine-checked list of compared equations and errata."""


def render(env, papers, versions):
    return env.get_template("report/REPORT.md.j2").render(papers=papers, versions=versions).rstrip() + "\n"
