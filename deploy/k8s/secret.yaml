# The API key, 16 or more characters. Left empty on purpose: the service refuses to start
# with it empty (GLSEQ_API_KEY), so fill it, or create the Secret instead:
#   kubectl create secret generic glseqnet-api-key --from-literal=api-key=$(openssl rand -hex 16)
apiVersion: v1
kind: Secret
metadata:
  name: glseqnet-api-key
type: Opaque
stringData:
  api-key: ""
