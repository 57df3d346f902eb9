# The service: any replica takes any step of any session (they share Redis).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: glseqnet
spec:
  replicas: 3
  selector:
    matchLabels:
      app: glseqnet
  template:
    metadata:
      labels:
        app: glseqnet
    spec:
      containers:
        - name: api
          image: glseqnet:0.1.0  # docker build -t glseqnet:0.1.0 . (the repo's Dockerfile)
          command: ["python", "-m", "service", "--host", "0.0.0.0", "--port", "8000"]
          ports:
            - name: http
              containerPort: 8000
          env:
            - name: GLSEQ_SESSION_STORE
              value: redis://redis:6379/0
            - name: GLSEQ_API_KEY
              valueFrom:
                secretKeyRef:
                  name: glseqnet-api-key
                  key: api-key
            # Whose X-Forwarded-For counts: no proxy here (the Service passes a client's own
            # address), so none. Behind an ingress, name its controller's pods only (their
            # CIDR), never "*": any peer could then name itself (docs/deployment.md).
            - name: FORWARDED_ALLOW_IPS
              value: "127.0.0.1"
          # Ready once the model is loaded and warmed up; alive while the process answers.
          readinessProbe:
            httpGet:
              path: /readyz
              port: http
            periodSeconds: 5
            failureThreshold: 2
          livenessProbe:
            httpGet:
              path: /healthz
              port: http
            initialDelaySeconds: 30
            periodSeconds: 10
            failureThreshold: 3
          resources:
            requests:  # the HPA's CPU target is a share of this
              cpu: "1"
              memory: 512Mi
            limits:
              memory: 1Gi
