# Build from the repository root: docker build -f services/orchestrator/Dockerfile .
FROM python:3.11.7-slim-bookworm
RUN apt-get update && apt-get install -y --no-install-recommends libgl1 libgomp1 libusb-1.0-0 libegl1 && rm -rf /var/lib/apt/lists/*
WORKDIR /app
COPY requirements.txt ./
COPY services/orchestrator/requirements.in services/orchestrator/
# The root lock pins every version; this service installs only its own subset.
RUN pip install --no-cache-dir -c requirements.txt -r services/orchestrator/requirements.in
COPY pyproject.toml ./
COPY ovalgrasp ovalgrasp
COPY services services
COPY sim sim
RUN pip install --no-cache-dir --no-deps .
USER 10001
EXPOSE 8080 9090
CMD ["python", "-m", "orchestrator.app", "--host", "0.0.0.0", "--port", "8080"]
