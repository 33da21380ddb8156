# Build from the repository root: docker build -f services/llm-decomposer/Dockerfile .
FROM python:3.11.7-slim-bookworm
WORKDIR /app
COPY requirements.txt ./
COPY services/llm-decomposer/requirements.in services/llm-decomposer/
# The root lock pins every version; this service installs only its own subset.
RUN pip install --no-cache-dir -c requirements.txt -r services/llm-decomposer/requirements.in
COPY pyproject.toml ./
COPY ovalgrasp ovalgrasp
COPY services services
COPY sim sim
RUN pip install --no-cache-dir --no-deps .
USER 10001
EXPOSE 50051 9090
CMD ["python", "-m", "llm_decomposer.server", "--host", "0.0.0.0", "--port", "50051", "--metrics-port", "9090"]
