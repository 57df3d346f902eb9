apiVersion: v1
kind: Service
metadata:
  name: glseqnet
spec:
  selector:
    app: glseqnet
  ports:
    - name: http
      port: 80
      targetPort: http
