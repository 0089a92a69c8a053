"""``draggn serve``: the HTTP API and a web page to type commands and watch the robot."""

from __future__ import annotations

import argparse

from draggn.errors import DraggnError


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "serve",
        help="serve the HTTP API and a web page (type a command, watch the robot)",
        description=(
            "Serve the web page at / and the JSON API at /api/run and /api/world. Binds to "
            "127.0.0.1 unless --host says otherwise. Needs the 'web' extra "
            "(pip install 'draggn[web]')."
        ),
    )
    parser.add_argument("--host", default="127.0.0.1", help="address to bind (127.0.0.1)")
    parser.add_argument("--port", type=int, default=8000, help="port (8000)")
    parser.add_argument("--model", metavar="DIR", help="a model directory (default: embedded)")
    parser.set_defaults(handler=serve)


def serve(args: argparse.Namespace) -> int:
    try:
        import uvicorn

        from draggn.server.app import create_app
    except ImportError as error:
        raise DraggnError(
            f"draggn serve needs the web extra ({error.name} is missing): pip install 'draggn[web]'"
        ) from None
    from draggn.pipeline import Predictor
    from draggn.pipeline.default_model import default_model_dir
    from draggn.pipeline.predictor import SERVER_SETTINGS

    # load (or train) the model once, before accepting requests
    predictor = Predictor.load(args.model, SERVER_SETTINGS)
    app = create_app(lambda: predictor, model_directory=args.model or default_model_dir())
    print(f"draggn: serving on http://{args.host}:{args.port}/ (Ctrl-C to stop)")
    uvicorn.run(app, host=args.host, port=args.port, log_level="warning")
    return 0
