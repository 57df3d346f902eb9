# The serving image: onnxruntime, OpenCV, FastAPI; no torch, no training tools.
FROM python:3.11-slim AS build
WORKDIR /src
COPY pyproject.toml README.md ./
COPY service/ service/
COPY export/__init__.py export/__init__.py
# The redis extra (the Redis client, pure Python): replicas sharing sessions (deploy/).
RUN pip install --no-cache-dir --prefix=/install .[redis]

FROM python:3.11-slim
RUN useradd --create-home --uid 10001 glseq
COPY --from=build /install /usr/local
WORKDIR /app
COPY weights/ weights/
RUN mkdir -p /app/var && chown glseq /app/var
USER glseq
ENV GLSEQ_MODEL_PATH=/app/weights/glseqnet.onnx \
    GLSEQ_SESSION_DB=/app/var/sessions.db \
    PYTHONUNBUFFERED=1
EXPOSE 8000
# /readyz needs no API key (service/http/app.py, ApiKey), so this works with GLSEQ_API_KEY set.
HEALTHCHECK --interval=10s --timeout=3s --start-period=20s --retries=3 \
    CMD python -c "import urllib.request,sys; sys.exit(urllib.request.urlopen('http://127.0.0.1:8000/readyz', timeout=2).status != 200)"
CMD ["python", "-m", "service", "--host", "0.0.0.0", "--port", "8000"]
