"""Registry entries: each derived formula against its printed transcription."""


def entries(progress):
    return [], {}
