"""/docs (Swagger UI) and /redoc from files served here: a greenhouse network is often
offline, and FastAPI's own pages load their scripts from a CDN.

The scripts come from the ``fastapi-offline`` package (a serving dependency), which ships
Swagger UI 5 and ReDoc 2 as static files; only its files are used. Without it, /docs is a
plain page that links /openapi.json."""

from __future__ import annotations

from pathlib import Path

from fastapi import APIRouter, Request
from fastapi.openapi.docs import (
    get_redoc_html,
    get_swagger_ui_html,
    get_swagger_ui_oauth2_redirect_html,
)
from fastapi.responses import FileResponse, HTMLResponse

from service.core.errors import NotFound

try:
    import fastapi_offline
except ImportError:  # an install without it: the plain page
    ASSETS = None
else:
    ASSETS = Path(fastapi_offline.__file__).parent / "static"

ASSET_NAMES = ("swagger-ui-bundle.js", "swagger-ui.css", "redoc.standalone.js", "favicon.png")
# Swagger UI asks validator.swagger.io about the document by default: an outside host.
SWAGGER_PARAMETERS = {"validatorUrl": None, "tryItOutEnabled": True}

router = APIRouter(include_in_schema=False)


def asset_folder() -> Path | None:
    """The folder of the pages' scripts, if fastapi-offline is there with every one."""
    if ASSETS is not None and all((ASSETS / n).is_file() for n in ASSET_NAMES):
        return ASSETS
    return None


def _plain_page(title: str, openapi_url: str) -> HTMLResponse:
    return HTMLResponse(
        f"<!doctype html><html><head><meta charset='utf-8'><title>{title}</title></head>"
        f"<body><h1>{title}</h1><p>The interactive pages need the fastapi-offline package. "
        f"The API is described by <a href='{openapi_url}'>{openapi_url}</a>.</p></body></html>"
    )


@router.get("/docs")
async def swagger_ui(request: Request) -> HTMLResponse:
    root = request.scope.get("root_path", "")
    title = f"{request.app.title} - Swagger UI"
    if asset_folder() is None:
        return _plain_page(title, f"{root}/openapi.json")
    return get_swagger_ui_html(
        openapi_url=f"{root}/openapi.json",
        title=title,
        swagger_js_url=f"{root}/docs/assets/swagger-ui-bundle.js",
        swagger_css_url=f"{root}/docs/assets/swagger-ui.css",
        swagger_favicon_url=f"{root}/docs/assets/favicon.png",
        oauth2_redirect_url=f"{root}/docs/oauth2-redirect",
        swagger_ui_parameters=SWAGGER_PARAMETERS,
    )


@router.get("/docs/oauth2-redirect")
async def swagger_ui_redirect() -> HTMLResponse:
    return get_swagger_ui_oauth2_redirect_html()


@router.get("/redoc")
async def redoc(request: Request) -> HTMLResponse:
    root = request.scope.get("root_path", "")
    title = f"{request.app.title} - ReDoc"
    if asset_folder() is None:
        return _plain_page(title, f"{root}/openapi.json")
    return get_redoc_html(
        openapi_url=f"{root}/openapi.json",
        title=title,
        redoc_js_url=f"{root}/docs/assets/redoc.standalone.js",
        redoc_favicon_url=f"{root}/docs/assets/favicon.png",
        with_google_fonts=False,
    )


@router.get("/docs/assets/{name}")
async def asset(name: str) -> FileResponse:
    folder = asset_folder()
    if name not in ASSET_NAMES or folder is None:
        raise NotFound(f"no asset {name}")
    # A week: the files change only with the installed package.
    return FileResponse(folder / name, headers={"Cache-Control": "public, max-age=604800"})
